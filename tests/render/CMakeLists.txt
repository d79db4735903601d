# Renderer tests: golden images, scene state from mission records, cameras, the MP4 writer, live
# frames equal to trace frames, option errors; and the `flotilla render` command end to end.
flotilla_test(render_tests
  SOURCES sanitizer_options.cc render_fixtures.cc golden_test.cc scene_state_test.cc camera_test.cc video_test.cc
          live_vs_trace_test.cc job_errors_test.cc session_video_test.cc
  DEPS flotilla::render_live flotilla::world flotilla::test_support)
target_compile_definitions(render_tests PRIVATE
  FLOTILLA_RENDER_ARTIFACTS="${CMAKE_CURRENT_BINARY_DIR}/artifacts")

flotilla_test(cli_render_tests
  SOURCES cli_render_test.cc render_fixtures.cc sanitizer_options.cc
  DEPS flotilla::render flotilla::trace flotilla::test_support)
add_dependencies(cli_render_tests flotilla)  # runs it (tests/support/cli.h)

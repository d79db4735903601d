# render_bench: frames per second at 1280x720 (10 and 100 boats, render only and render + encode on
# two threads), the encoder alone on synthetic frames, and a bare GL clear + draw + read-back loop.
add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE flotilla::render flotilla::world benchmark::benchmark_main)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(render_bench PRIVATE FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flotilla_warnings(render_bench)

# scene_state_bench: the scene state of one frame on a 1-minute and a 1-hour mission trace.
add_executable(scene_state_bench scene_state_bench.cc)
target_link_libraries(scene_state_bench PRIVATE flotilla::render benchmark::benchmark_main)
target_include_directories(scene_state_bench PRIVATE ${PROJECT_SOURCE_DIR})
flotilla_warnings(scene_state_bench)

# flotilla_test_support: what the test binaries share: temporary folders, in-memory builtin: files,
# the source and ../shared folders, and running the real `flotilla` binary (captured, or
# interrupted with SIGINT). Only this library is compiled with the folders' absolute paths.
add_library(flotilla_test_support STATIC temp_dir.cc builtin_files.cc cli.cc
  source_paths.cc)
add_library(flotilla::test_support ALIAS flotilla_test_support)
target_include_directories(flotilla_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flotilla_test_support PUBLIC flotilla::core)
# The binary's path only: a test that runs it adds add_dependencies(<test> flotilla).
target_compile_definitions(flotilla_test_support PRIVATE
  FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLOTILLA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared" FLOTILLA_BINARY="$<TARGET_FILE:flotilla>")
flotilla_warnings(flotilla_test_support)

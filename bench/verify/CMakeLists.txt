# verify_bench: the plan verifier's state-space exploration (states/s, edges/s, stored bytes/state).
add_executable(verify_bench verify_bench.cc)
target_link_libraries(verify_bench PRIVATE flotilla::verify flotilla::spn benchmark::benchmark_main)
target_include_directories(verify_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(verify_bench PRIVATE FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flotilla_warnings(verify_bench)

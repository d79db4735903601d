# ptnet_bench: state-space search of P/T nets (states/s, edges/s, bytes/state; full and stubborn).
add_executable(ptnet_bench ptnet_bench.cc)
target_link_libraries(ptnet_bench PRIVATE flotilla::spn benchmark::benchmark_main)
target_include_directories(ptnet_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(ptnet_bench PRIVATE FLOTILLA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
flotilla_warnings(ptnet_bench)

# spn_bench: input-event dispatch plus firing throughput of the SPN runtime (Google Benchmark).
add_executable(spn_bench spn_bench.cc)
target_link_libraries(spn_bench PRIVATE flotilla::spn benchmark::benchmark_main)
target_include_directories(spn_bench PRIVATE ${PROJECT_SOURCE_DIR})
flotilla_warnings(spn_bench)

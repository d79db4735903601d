# queueing_bench: events per second of the team model, Table 6.2 (3 policies x 20 runs) and one
# LocalState-OQ training run of 5000 episodes (Google Benchmark; docs/balking.md).
add_executable(queueing_bench queueing_bench.cc)
target_link_libraries(queueing_bench PRIVATE flotilla::balking benchmark::benchmark_main)
target_include_directories(queueing_bench PRIVATE ${PROJECT_SOURCE_DIR})
flotilla_warnings(queueing_bench)

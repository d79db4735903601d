# sim_bench: full model vs bare Bullet per boat-step, 1..1000 boats, both fidelities (Google Benchmark).
add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE flotilla::perf benchmark::benchmark_main)
target_include_directories(sim_bench PRIVATE ${PROJECT_SOURCE_DIR})
flotilla_warnings(sim_bench)

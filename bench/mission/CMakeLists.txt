# mission_bench: wall time of whole mission runs (load, plan, simulate to the plan's end).
add_executable(mission_bench mission_bench.cc)
target_link_libraries(mission_bench PRIVATE flotilla::session benchmark::benchmark_main)
target_include_directories(mission_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(mission_bench PRIVATE FLOTILLA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flotilla_warnings(mission_bench)

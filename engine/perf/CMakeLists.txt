# engine/perf: the simulation benchmark cases shared by `flotilla bench` and bench/sim/sim_bench,
# and the timing of one case (flotilla bench).
flotilla_library(perf
  SOURCES sim_cases.cc case_timing.cc)

# engine/perf: the simulation benchmark cases shared by `flotilla bench` and bench/sim/sim_bench.
flotilla_library(perf
  SOURCES sim_cases.cc
  PUBLIC_DEPS flotilla::sim flotilla::physics flotilla::model flotilla::world)

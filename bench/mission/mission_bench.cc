// Wall time of whole mission runs: load the scenario (world, plans, random locations), build the
// loop and the mission layer, and simulate until the plan completes. Reported, never asserted
// (docs/benchmarks.md). Counters: simulated seconds per run and the real-time factor. Each run is a
// session::RunSession, as `flotilla run` makes it (event counts and the summary included).
#include <benchmark/benchmark.h>

#include <string>

#include "engine/session/run_session.h"

namespace flotilla::mission {
namespace {

const std::string kRoot = FLOTILLA_SOURCE_DIR;

void run_scenario(benchmark::State& state, const std::string& path, RunOverrides overrides) {
  double sim_s = 0.0;
  int completed = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    overrides.seed = seed++;  // a table varies the seed: so does the benchmark
    session::RunSettings settings;
    settings.scenario = path;
    settings.overrides = overrides;
    session::RunSession run(settings);
    const session::RunResult& r = run.run();
    sim_s += r.summary.at("sim_time_s").get<double>();
    completed += r.summary.at("mission").at("plan_completed").get<bool>() ? 1 : 0;
  }
  state.counters["sim_s_per_run"] =
      benchmark::Counter(sim_s / static_cast<double>(state.iterations()));
  state.counters["completed"] =
      benchmark::Counter(static_cast<double>(completed) / static_cast<double>(state.iterations()));
  state.counters["real_time_factor"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}

// The default scenario of `flotilla run` (3 boats, 20 locations, full fidelity at 240 Hz).
void BM_DefaultScenario(benchmark::State& state) {
  run_scenario(state, kRoot + "/worlds/clv_lake.yaml", {});
}
BENCHMARK(BM_DefaultScenario)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same mission in planar fidelity (40 Hz).
void BM_DefaultScenarioPlanar(benchmark::State& state) {
  RunOverrides o;
  o.fidelity = world::Fidelity::kPlanar;
  run_scenario(state, kRoot + "/worlds/clv_lake.yaml", o);
}
BENCHMARK(BM_DefaultScenarioPlanar)->Unit(benchmark::kMillisecond)->UseRealTime();

// Issue 4's target: 5 boats, 30 locations, clv_interrupts, planar: < 0.2 s per run.
void BM_Clv5x30Planar(benchmark::State& state) {
  run_scenario(state, kRoot + "/bench/mission/clv_5x30.yaml", {});
}
BENCHMARK(BM_Clv5x30Planar)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same in full fidelity.
void BM_Clv5x30Full(benchmark::State& state) {
  RunOverrides o;
  o.fidelity = world::Fidelity::kFull;
  run_scenario(state, kRoot + "/bench/mission/clv_5x30.yaml", o);
}
BENCHMARK(BM_Clv5x30Full)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace flotilla::mission

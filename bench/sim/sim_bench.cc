// Google Benchmark cases of the simulation core: BM_FullModel (forces, controllers, batteries)
// and BM_Bare (the same bodies, bare Bullet) for {1, 10, 100, 1000} boats x {full, planar}.
// Counters: us_per_boat_step and real_time_factor. `flotilla bench` prints the same cases as a
// table.
#include <benchmark/benchmark.h>

#include <memory>

#include "engine/perf/sim_cases.h"

namespace {

using flotilla::world::Fidelity;

// Long enough that no boat reaches the end of its path however many iterations run.
constexpr double kPathLength_m = 20000.0;

Fidelity fidelity_arg(const benchmark::State& state) {
  return state.range(1) == 0 ? Fidelity::kFull : Fidelity::kPlanar;
}

std::shared_ptr<const flotilla::model::BoatModel> bench_model() {
  static const auto m = flotilla::perf::bench_model(flotilla::model::default_boat_model());
  return m;
}

void set_counters(benchmark::State& state, int boats, Fidelity f) {
  const double dt = flotilla::perf::default_dt_for(f);
  const double iters = static_cast<double>(state.iterations());
  // Rate counters divide by wall time: sim seconds per second = real-time factor.
  state.counters["real_time_factor"] = benchmark::Counter(iters * dt, benchmark::Counter::kIsRate);
  state.counters["us_per_boat_step"] = benchmark::Counter(
      iters * boats * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(flotilla::perf::fidelity_name(f));
}

void BM_FullModel(benchmark::State& state) {
  const int boats = static_cast<int>(state.range(0));
  const Fidelity f = fidelity_arg(state);
  auto sim =
      flotilla::perf::make_full(bench_model(), flotilla::perf::make_case(boats, f, kPathLength_m));
  const long warm =
      static_cast<long>(1.0 / flotilla::perf::default_dt_for(f));  // 1 s: boats get going
  for (long i = 0; i < warm; ++i) sim->step();
  for (auto _ : state) sim->step();
  set_counters(state, boats, f);
}

void BM_Bare(benchmark::State& state) {
  const int boats = static_cast<int>(state.range(0));
  const Fidelity f = fidelity_arg(state);
  auto bare =
      flotilla::perf::make_bare(bench_model(), flotilla::perf::make_case(boats, f, kPathLength_m));
  const long warm = static_cast<long>(1.0 / flotilla::perf::default_dt_for(f));
  for (long i = 0; i < warm; ++i) bare->step();
  for (auto _ : state) bare->step();
  set_counters(state, boats, f);
}

// Args: boats, fidelity (0 = full, 1 = planar).
void cases(benchmark::internal::Benchmark* b) {
  b->ArgNames({"boats", "planar"});
  for (int fid : {0, 1})
    for (int n : {1, 10, 100, 1000}) b->Args({n, fid});
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_FullModel)->Apply(cases);
BENCHMARK(BM_Bare)->Apply(cases);

}  // namespace

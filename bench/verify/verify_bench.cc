// Throughput of the plan verifier (engine/verify): explore() and check_properties() on shipped
// plans with a few team sizes. Counters: states, states/s and edges/s (per wall second), stored
// bytes per state (StateSpace::stored_bytes: nodes, edges, interned facts, keys; not the frontier's
// runtime states). `--without-event ProxyPathFailed` cases explore the same space as the verifier
// before terminal places (no boat strands), so they compare across versions. Run:
// build/release/bin/verify_bench --benchmark_filter=clv_interrupts
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "engine/spn/plan_loader.h"
#include "engine/verify/properties.h"
#include "engine/verify/state_space.h"

namespace flotilla::verify {
namespace {

std::shared_ptr<const spn::PlanLibrary> load(const std::string& relative) {
  static const auto catalogue =
      std::make_shared<const spn::EventCatalogue>(spn::EventCatalogue::standard());
  DiagnosticSink sink;
  return spn::load_plan(std::string(FLOTILLA_SOURCE_DIR) + "/" + relative, catalogue, sink);
}

void verify(benchmark::State& state, const std::string& plan, int boats, bool no_flat_battery,
            std::uint64_t max_states) {
  const auto library = load(plan);
  if (!library) {
    state.SkipWithError("plan does not load");
    return;
  }
  VerifyOptions o;
  o.boats = boats;
  o.max_states = max_states;
  if (no_flat_battery) o.without_events = {"ProxyPathFailed"};
  std::uint64_t states = 0, edges = 0, bytes = 0;
  for (auto _ : state) {
    (void)_;
    const StateSpace space = explore(library, o);
    const VerifyReport report = check_properties(space);
    benchmark::DoNotOptimize(report.properties.size());
    states = space.nodes.size();
    edges = space.edge_count;
    bytes = space.stored_bytes();
  }
  const auto iterations = static_cast<double>(state.iterations());
  state.counters["states"] = static_cast<double>(states);
  state.counters["states/s"] =
      benchmark::Counter(static_cast<double>(states) * iterations, benchmark::Counter::kIsRate);
  state.counters["edges/s"] =
      benchmark::Counter(static_cast<double>(edges) * iterations, benchmark::Counter::kIsRate);
  state.counters["bytes/state"] = static_cast<double>(bytes) / static_cast<double>(states);
}

BENCHMARK_CAPTURE(verify, clv_interrupts_k2_no_flat, "plans/clv_interrupts.yaml", 2, true, 200000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(verify, clv_interrupts_k2, "plans/clv_interrupts.yaml", 2, false, 200000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(verify, clv_dangerous_area_k3, "plans/clv_dangerous_area.yaml", 3, true, 200000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(verify, clv_interrupts_reassign_k2, "plans/clv_interrupts_reassign.yaml", 2,
                  false, 200000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(verify, clv_interrupts_k3_first_50000, "plans/clv_interrupts.yaml", 3, true,
                  50000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace flotilla::verify

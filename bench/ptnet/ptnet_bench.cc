// State-space search throughput of P/T nets: the shipped Model Checking Contest nets with more than
// 50 000 markings and the generated dining philosophers (n = 10 to 17, 3^n markings: 17 is 129 M,
// about 2.6 GiB), each full (with the liveness pass off: the search alone), with stubborn sets and
// with hash compaction. Counters: states/s,
// edges/s, bytes/state (the store's memory over the states stored). One iteration per case for the
// big ones. Run: build/release/bin/ptnet_bench --benchmark_filter=philosophers/12
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <utility>

#include "engine/core/file_io.h"
#include "engine/spn/pt_generators.h"
#include "engine/spn/pt_net.h"
#include "engine/spn/pt_state_store.h"

namespace flotilla::spn {
namespace {

enum class Mode { kFull, kStubborn, kHashCompaction };

void search(benchmark::State& state, const std::shared_ptr<const PtNet>& net, Mode mode) {
  PtSearchOptions o;
  o.stubborn = mode == Mode::kStubborn;
  o.hash_compaction = mode == Mode::kHashCompaction;
  o.liveness = false;
  o.max_states = PtStateStore::kMaxStates;
  PtAnalysis a;
  for (auto _ : state) {
    (void)_;
    a = analyse(*net, o);
    benchmark::DoNotOptimize(a.states);
  }
  const auto iterations = static_cast<double>(state.iterations());
  state.counters["states"] = static_cast<double>(a.states);
  state.counters["states/s"] =
      benchmark::Counter(static_cast<double>(a.states) * iterations, benchmark::Counter::kIsRate);
  state.counters["edges/s"] =
      benchmark::Counter(static_cast<double>(a.edges) * iterations, benchmark::Counter::kIsRate);
  state.counters["bytes/state"] = static_cast<double>(a.store_bytes) /
                                  static_cast<double>(std::max<std::uint64_t>(a.states, 1));
  state.counters["packed_bytes"] = a.state_bytes;
  if (!a.complete) state.SkipWithError("incomplete search");
}

void add(const std::string& name, const std::shared_ptr<const PtNet>& net, int iterations) {
  for (const auto& [m, suffix] :
       {std::pair{Mode::kFull, "/full"}, std::pair{Mode::kStubborn, "/stubborn"},
        std::pair{Mode::kHashCompaction, "/hashcompact"}}) {
    const Mode mode = m;  // a lambda cannot capture a structured binding before C++20 in clang 15
    auto* b = benchmark::RegisterBenchmark(
        (name + suffix).c_str(), [net, mode](benchmark::State& s) { search(s, net, mode); });
    b->Unit(benchmark::kMillisecond)->UseRealTime();
    if (iterations > 0) b->Iterations(iterations);
  }
}

const bool registered = [] {
  // ../shared next to the source tree, or FLOTILLA_SHARED_DIR from the environment.
  const char* shared = std::getenv("FLOTILLA_SHARED_DIR");
  const std::string dir = std::string(shared ? shared : FLOTILLA_SHARED_DIR) + "/data/pnml";
  for (const char* model : {"Philosophers-PT-000010", "RefineWMG-PT-002002"}) {
    const auto text = read_file(dir + "/" + model + "/model.pnml");
    if (!text) continue;  // no ../shared: the generated nets only
    DiagnosticSink sink;
    auto net = import_pnml(*text, model, sink);
    if (net) add(model, std::make_shared<const PtNet>(std::move(*net)), 0);
  }
  for (int n = 10; n <= 17; ++n) {
    add("philosophers/" + std::to_string(n), std::make_shared<const PtNet>(dining_philosophers(n)),
        n >= 12 ? 1 : 0);
  }
  return true;
}();

}  // namespace
}  // namespace flotilla::spn

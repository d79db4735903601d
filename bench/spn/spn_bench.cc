// Dispatch + firing throughput: 1000 proxy tokens, 100 lanes (a place with ProxyExecutePath and a
// transition on ProxyPathCompleted that takes the relevant token back into its lane), and a chosen
// number of active input events (live output-event instances awaiting a reply, one per moving
// proxy). Each iteration posts one reply, matches it, fires, re-enters the lane and emits a new
// output event to the handler. Timings are reported, never asserted.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/core/file_io.h"
#include "engine/spn/plan_loader.h"
#include "engine/spn/runtime.h"

namespace flotilla::spn {
namespace {

constexpr int kLanes = 100;
constexpr int kProxies = 1000;

const std::string& bench_plan_text() {
  static const std::string text = [] {
    std::string s =
        "flotilla_plan: 1\nname: bench\nplaces:\n  - {name: start, start: true}\n"
        "  - {name: idle}\n  - {name: end, end: true}\n";
    for (int i = 0; i < kLanes; ++i) {
      s += "  - {name: lane" + std::to_string(i) +
           ", suppress: [no_battery_handling], outputs: [ProxyExecutePath]}\n";
    }
    s +=
        "transitions:\n"
        "  - {name: park, inputs: [CheckReturn], from: {start: '>= 1 G'}, to: {idle: take all P}}\n"
        "  - {name: finish, inputs: [AbortMissionReceived], from: {start: '>= 1 G'}, "
        "to: {end: take 1 G}}\n";
    for (int i = 0; i < kLanes; ++i) {
      const std::string lane = "lane" + std::to_string(i);
      s += "  - {name: assign" + std::to_string(i) +
           ", inputs: [{event: OperatorInterruptReceived, where: {name: " + lane +
           "}}], from: {idle: '>= 1 RT'}, to: {" + lane + ": take all RT}}\n";
      s += "  - {name: step" + std::to_string(i) + ", inputs: [ProxyPathCompleted], from: {" +
           lane + ": '>= 1 RT'}, to: {" + lane + ": take all RT}}\n";
    }
    return s;
  }();
  return text;
}

std::shared_ptr<const PlanLibrary> bench_library() {
  static std::shared_ptr<const PlanLibrary> lib = [] {
    register_builtin_file("bench/spn_bench.yaml", bench_plan_text());
    return load_plan_or_throw("builtin:bench/spn_bench.yaml",
                              std::make_shared<const EventCatalogue>(EventCatalogue::standard()));
  }();
  return lib;
}

void dispatch_and_fire(benchmark::State& state, bool record) {
  const int active = static_cast<int>(state.range(0));
  RuntimeOptions options;
  options.record = record;
  Runtime rt(bench_library(), options);
  std::vector<OutputId> cause_of(kProxies, 0);
  rt.on_output("ProxyExecutePath", [&](const OutputEvent& e) {
    for (const Token& t : e.tokens) cause_of[static_cast<std::size_t>(t.proxy)] = e.id;
  });
  for (int p = 0; p < kProxies; ++p) rt.add_proxy("boat" + std::to_string(p));
  rt.start();
  InputEvent park;
  park.class_name = "CheckReturn";
  rt.post(park);
  rt.run_pending();
  for (int p = 0; p < active; ++p) {
    InputEvent assign;
    assign.class_name = "OperatorInterruptReceived";
    assign.relevant_proxies = {p};
    assign.fields["name"] = Value::string("lane" + std::to_string(p % kLanes));
    rt.post(std::move(assign));
  }
  rt.run_pending();
  if (rt.live_outputs() != static_cast<std::size_t>(active)) {
    state.SkipWithError("setup did not reach the wanted number of active input events");
    return;
  }
  rt.clear_records();
  int next = 0;
  std::int64_t events = 0;
  for (auto _ : state) {
    const ProxyId p = next;
    next = next + 1 == active ? 0 : next + 1;
    InputEvent e;
    e.class_name = "ProxyPathCompleted";
    e.cause = cause_of[static_cast<std::size_t>(p)];
    e.relevant_proxies.push_back(p);
    rt.post(std::move(e));
    rt.run_pending();
    if (record && (++events & 0x3fff) == 0) rt.clear_records();  // bound memory
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["active_input_events"] = static_cast<double>(rt.live_outputs());
  state.counters["proxy_tokens"] = kProxies;
}

void BM_DispatchAndFire(benchmark::State& state) {
  dispatch_and_fire(state, false);
}
void BM_DispatchAndFireRecorded(benchmark::State& state) {
  dispatch_and_fire(state, true);
}

BENCHMARK(BM_DispatchAndFire)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_DispatchAndFireRecorded)->Arg(10)->Arg(100)->Arg(1000);

}  // namespace
}  // namespace flotilla::spn

// Scene state per frame (Google Benchmark) on synthetic mission traces of 1 minute and 1 hour:
// frames at 30 per simulated second from the middle of the trace on, as a video render walks it.
// A frame's cost must not grow with the length of the trace before it.
#include <benchmark/benchmark.h>

#include <string>

#include "render/scene_state.h"

namespace flotilla::render {
namespace {

constexpr double kFrameStepS = 1.0 / 30.0;
constexpr int kBoats = 5;

void add(sim::Trace& t, std::int64_t tick, double time_s, sim::MissionPayload payload) {
  t.mission.push_back({tick, time_s, std::move(payload)});
}

// Five boats sampled at 10 Hz and about 13 mission records a second (plan-runtime records, a
// marking, boat states, visits, operator actions, incidents), like a busy mission run.
// "<prefix><n>", appended piece by piece: `"b" + std::to_string(n)` trips GCC 12's bogus
// -Wrestrict in the release build (PR 105651).
std::string numbered(char prefix, int n) {
  std::string s(1, prefix);
  s += std::to_string(n);
  return s;
}

sim::Trace mission_trace(double duration_s) {
  sim::Trace t;
  for (int l = 0; l < 40; ++l) {
    t.header.world.locations.push_back({numbered('L', l), {l * 5.0, 10.0}, {}});
  }
  for (int b = 0; b < kBoats; ++b) t.header.boats.push_back({numbered('b', b), "m", ""});
  const int ticks = static_cast<int>(duration_s * 10);
  for (int k = 0; k <= ticks; ++k) {
    sim::TraceSample s;
    s.tick = k;
    s.time_s = 0.1 * k;
    for (int b = 0; b < kBoats; ++b) {
      sim::TraceBoatState st;
      st.x_m = 0.1 * k + b;
      st.y_m = b * 3.0;
      st.mode = 2;
      s.boats.push_back(st);
    }
    t.samples.push_back(std::move(s));
  }
  const std::string spn =
      R"({"kind":"fired","transition":"visit_next","instance":3,"tokens":[["proxy","b1"]]})";
  const sim::BoatMissionState states[] = {
      sim::BoatMissionState::kVisiting, sim::BoatMissionState::kWaiting,
      sim::BoatMissionState::kRecharging, sim::BoatMissionState::kAssembling};
  const sim::PlanRunStatus status[] = {sim::PlanRunStatus::kRunning, sim::PlanRunStatus::kAborted,
                                       sim::PlanRunStatus::kCompleted};
  for (int sec = 0; sec < static_cast<int>(duration_s); ++sec) {
    const double ts = sec;
    const std::int64_t tick = sec * 10;
    const std::string boat = numbered('b', sec % kBoats);
    for (int k = 0; k < 10; ++k) add(t, tick, ts, sim::SpnRuntimeRecord{spn});
    add(t, tick, ts,
        sim::PlanMarking{
            {{"survey/visiting", 4 - sec % 2}, {"survey/recharge", sec % 2}, {"survey/x", 1}}});
    if (sec % 5 == 0) add(t, tick, ts, sim::BoatStateChanged{boat, states[sec % 4]});
    if (sec % 30 == 0) {
      const int l = (sec / 30) % 40;
      add(t, tick, ts, sim::LocationVisited{boat, numbered('L', l), l});
    }
    if (sec % 60 == 0) {
      add(t, tick, ts, sim::OperatorAction{sim::OperatorActionKind::kAbortPlan, "", boat, 1});
    }
    if (sec % 60 == 1) add(t, tick, ts, sim::PlanStatusChanged{"survey", status[sec % 3]});
    if (sec % 300 == 0) {
      add(t, tick, ts, sim::IncidentBegin{{sim::IncidentKind::kBatteryPullout, boat, sec / 300}});
    }
    if (sec % 300 == 100) {
      const std::string b = numbered('b', (sec - 100) % kBoats);
      add(t, tick, ts, sim::IncidentEnd{{sim::IncidentKind::kBatteryPullout, b, sec / 300}});
    }
  }
  return t;
}

// range(0): the trace's length in seconds. The frames a render job asks for: the cursor applies
// each record once (after catching up to the middle before the timing starts).
void BM_SceneStatePerFrame(benchmark::State& state) {
  const double duration = static_cast<double>(state.range(0));
  const sim::Trace trace = mission_trace(duration);
  const double start = duration / 2;
  SceneStateCursor cursor;
  benchmark::DoNotOptimize(cursor.at(trace, start, 60.0).operator_clicks);
  double t = start;
  for (auto _ : state) {
    SceneState s = cursor.at(trace, t, 60.0);
    benchmark::DoNotOptimize(s.operator_clicks);
    t += kFrameStepS;
    if (t > duration) t = start;  // an earlier time: the cursor starts again
  }
  state.counters["records"] = static_cast<double>(trace.mission.size());
}

// The same frames, each from the first record (make_scene_state, as every frame was computed
// before the cursor).
void BM_SceneStateFromStart(benchmark::State& state) {
  const double duration = static_cast<double>(state.range(0));
  const sim::Trace trace = mission_trace(duration);
  const double start = duration / 2;
  double t = start;
  for (auto _ : state) {
    SceneState s = make_scene_state(trace, t, 60.0);
    benchmark::DoNotOptimize(s.operator_clicks);
    t += kFrameStepS;
    if (t > duration) t = start;
  }
  state.counters["records"] = static_cast<double>(trace.mission.size());
}

BENCHMARK(BM_SceneStatePerFrame)->Arg(60)->Arg(3600)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SceneStateFromStart)->Arg(60)->Arg(3600)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace flotilla::render

// In-memory trace recording, tick for tick as sim::TraceWriter.
#include "render/live_trace.h"

#include <algorithm>

#include "engine/sim/trace_writer.h"

namespace flotilla::render {

LiveTraceRecorder::LiveTraceRecorder(const sim::Simulation& sim) {
  trace_.header = sim::make_trace_header(sim);
  record_divisor_ = sim.record_divisor();
  trace_.samples.push_back(sim::make_trace_sample(sim));
}

void LiveTraceRecorder::on_step(const sim::Simulation& sim,
                                const std::vector<sim::SimEvent>& events) {
  if (finished_) return;
  for (const sim::SimEvent& e : events) {
    trace_.events.push_back({e.tick, e.time_s, e.boat >= 0 ? sim.boat_name(e.boat) : std::string(),
                             sim::to_string(e.kind), e.detail, e.value});
  }
  for (const sim::TraceMissionEvent& m : sim.last_mission_events()) trace_.mission.push_back(m);
  if (sim.tick() % record_divisor_ == 0) trace_.samples.push_back(sim::make_trace_sample(sim));
}

void LiveTraceRecorder::finish(const sim::Simulation& sim, const std::string& reason) {
  if (finished_) return;
  if (sim.tick() % record_divisor_ != 0) trace_.samples.push_back(sim::make_trace_sample(sim));
  trace_.end = sim::TraceEnd{sim.tick(), sim.time_s(), reason};
  finished_ = true;
}

void LiveTraceRecorder::drop_samples_before(double time_s) {
  auto& s = trace_.samples;
  const auto first_after = std::upper_bound(
      s.begin(), s.end(), time_s, [](double t, const sim::TraceSample& x) { return t < x.time_s; });
  if (first_after - s.begin() > 1) s.erase(s.begin(), first_after - 1);
}

}  // namespace flotilla::render

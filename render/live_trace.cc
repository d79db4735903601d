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
  trace_.events.insert(trace_.events.end(), events.begin(), events.end());
  const auto& records = sim.last_mission_records();
  trace_.mission.insert(trace_.mission.end(), records.begin(), records.end());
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

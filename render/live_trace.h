// The trace of a run kept in memory while it runs (a StepObserver, like sim::TraceWriter, and with
// the same records at the same ticks), so frames can be rendered during the run from exactly what
// a recorded trace would hold. Part of flotilla::render_live, the only render library that links
// the simulation.
#pragma once

#include <string>
#include <vector>

#include "engine/sim/simulation.h"
#include "engine/sim/trace_format.h"

namespace flotilla::render {

class LiveTraceRecorder : public sim::StepObserver {
 public:
  // The header and the sample at the current tick, as TraceWriter writes them.
  explicit LiveTraceRecorder(const sim::Simulation& sim);

  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& events) override;
  // The final sample (when not on the record grid) and the end record, as TraceWriter::finish.
  void finish(const sim::Simulation& sim, const std::string& reason);

  const sim::Trace& trace() const { return trace_; }
  // Time of the newest sample.
  double latest_sample_s() const { return trace_.samples.back().time_s; }
  // Forgets samples before t (keeping one at or before it), to bound memory on long runs; the
  // mission records, which the overlays accumulate, are all kept.
  void drop_samples_before(double time_s);

 private:
  sim::Trace trace_;
  int record_divisor_ = 1;
  bool finished_ = false;
};

}  // namespace flotilla::render

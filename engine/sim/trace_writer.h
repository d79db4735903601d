// Records a run into a trace file (see trace_format.h): boat states at the record rate and every
// event. Each complete record is flushed, so an interrupted run keeps a valid trace so far.
#pragma once

#include <fstream>
#include <string>

#include "engine/sim/simulation.h"
#include "engine/sim/trace_format.h"

namespace flotilla::sim {

class TraceWriter : public StepObserver {
 public:
  // Opens `path` and writes the header and the sample at the current tick. Throws
  // std::runtime_error when the file cannot be written.
  TraceWriter(const std::string& path, const Simulation& sim);
  ~TraceWriter() override;

  void on_step(const Simulation& sim, const std::vector<SimEvent>& events) override;
  // Writes the closing record (reason: "duration", "idle", "interrupted", "error: ...").
  void finish(const Simulation& sim, const std::string& reason);

  const std::string& path() const { return path_; }

 private:
  void write_sample(const Simulation& sim);
  void write_line(const std::string& line);

  std::string path_;
  std::ofstream out_;
  int record_divisor_ = 1;
  bool finished_ = false;
};

// The header a run of `sim` records (also used by tests and the renderer's live mode).
TraceHeader make_trace_header(const Simulation& sim);
// The recorded state of every boat of `sim` now.
TraceSample make_trace_sample(const Simulation& sim);

}  // namespace flotilla::sim

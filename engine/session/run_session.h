// One run of a scenario with everything a front end wants from it: the ScenarioRun, the observers
// that record it (trace, CSV, event counts, and any output or observer given to it, such as a
// video rendered as it goes), the stop request, how it ended, the exit status and the summary as
// one JSON value. `flotilla run`, `flotilla render SCENARIO`, the tests and the benchmarks all run
// scenarios through this (docs/architecture.md, "The session layer").
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/core/run_control.h"
#include "engine/mission/mission_stats.h"
#include "engine/mission/scenario_run.h"
#include "engine/sim/csv_writer.h"
#include "engine/sim/end_reason.h"
#include "engine/sim/run_summary.h"
#include "engine/sim/trace_writer.h"

namespace flotilla::session {

// A session that cannot start (the scenario, an output file, an output's own start): exit status
// 2. what() is the one-line error; diagnostics() the located lines to print before it (a loader's
// errors, the scenario's warnings).
class SetupError : public std::runtime_error {
 public:
  explicit SetupError(const std::string& message, std::vector<std::string> diagnostics = {})
      : std::runtime_error(message), diagnostics_(std::move(diagnostics)) {}
  const std::vector<std::string>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<std::string> diagnostics_;
};

// An output that fails while the run steps or finishes (a frame that cannot be written): the run
// ends with "error: <what>" and exit status 2.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A product of the run beside the trace, CSV and summary, e.g. a video rendered during the run
// (render::LiveVideo). It sees every step and is finished by the session after the last one.
class RunOutput : public sim::StepObserver {
 public:
  // Progress in the output's own units (frames); the session reports it instead of simulated
  // time when an output has some.
  virtual std::optional<Progress> progress() const { return std::nullopt; }
  // Everything it was asked for is out (RunSettings::stop_when_outputs_done).
  virtual bool done() const { return false; }
  // After the last step. `completed`: the run ended normally (duration, idle, plan completed, or
  // every output done) and nothing failed so far, so the output completes what is still due;
  // otherwise it closes what it has. Throws OutputError.
  virtual void finish(const sim::Simulation& sim, const sim::EndReason& end, bool completed) = 0;
  // A line for the user once the run ended (e.g. how many frames an interrupted video kept).
  virtual std::string end_note(const sim::EndReason& /*end*/) const { return {}; }
};

// Makes an output for a loaded run (its boats, duration, ...). Throws SetupError.
using OutputFactory = std::function<std::unique_ptr<RunOutput>(const sim::Simulation& sim)>;

struct RunSettings {
  std::string scenario;  // a path or builtin:...
  mission::RunOverrides overrides;
  std::string trace_path, csv_path, summary_path;  // empty: not written
  std::vector<OutputFactory> outputs;
  bool stop_when_outputs_done = false;  // end the run once every output is done
};

struct RunResult {
  int exit_status = exit_status::kOk;  // 0, 2 bad input, 3 physics diverged, 130 interrupted
  sim::EndReason end;
  double wall_time_s = 0.0;        // of the stepping
  nlohmann::ordered_json summary;  // what --summary writes
  std::string summary_text;        // the table for the terminal
};

class RunSession {
 public:
  // Loads the scenario, opens the trace and CSV, checks that the summary can be written, starts
  // the outputs. Throws SetupError (the warnings of the scenario are in its diagnostics).
  explicit RunSession(RunSettings settings);
  ~RunSession();
  RunSession(const RunSession&) = delete;
  RunSession& operator=(const RunSession&) = delete;

  mission::ScenarioRun& scenario_run() { return *run_; }
  sim::Simulation& simulation() { return run_->simulation(); }
  // Warnings of the scenario's files (located).
  const std::vector<Diagnostic>& warnings() const;

  // An observer that sees every step after the session's own; not owned, must outlive run().
  void add_observer(sim::StepObserver* observer);
  void add_output(std::unique_ptr<RunOutput> output);

  // Steps until the scenario ends, `control.stop` is requested or (stop_when_outputs_done) every
  // output is done; then finishes the trace, CSV and outputs and writes the summary. Errors are
  // reported through `control` and in the exit status: an output that fails (2), the physics
  // diverging (3), a stop request (130). Once per session.
  const RunResult& run(const JobControl& control = {});
  const RunResult& result() const { return result_; }

 private:
  void report_progress(const JobControl& control);
  bool outputs_done() const;

  RunSettings settings_;
  std::unique_ptr<mission::ScenarioRun> run_;
  sim::EventCounter counter_;
  std::unique_ptr<sim::TraceWriter> trace_;
  std::unique_ptr<sim::CsvWriter> csv_;
  std::vector<std::unique_ptr<RunOutput>> outputs_;
  RunResult result_;
  bool ran_ = false;
};

// Everything a front end does with a run, in one call: sets up (the errors and warnings go to
// `control.report`, exit status 2), runs and finishes. What is left for the caller is to print
// `summary_text` if it wants.
RunResult run_session(RunSettings settings, const JobControl& control);

// The summary of a run as --summary writes it: sim::summary_to_json, plus a "mission" object for a
// run with a mission.
nlohmann::ordered_json summary_json(const sim::RunSummary& run,
                                    const std::optional<mission::MissionStats>& mission);

}  // namespace flotilla::session

// RunSession: set-up with located errors, the stepping loop with its stop request and progress,
// the teardown that keeps what was recorded, the summary.
#include "engine/session/run_session.h"

#include <chrono>
#include <fstream>

#include "engine/mission/mission_summary.h"
#include "engine/physics/water_world.h"

namespace flotilla::session {
namespace {

std::vector<std::string> formatted(const std::vector<Diagnostic>& diagnostics) {
  std::vector<std::string> out;
  for (const Diagnostic& d : diagnostics) out.push_back(d.format());
  return out;
}

}  // namespace

nlohmann::ordered_json summary_json(const sim::RunSummary& run,
                                    const std::optional<mission::MissionStats>& mission) {
  nlohmann::ordered_json j = sim::summary_to_json(run);
  if (mission) j["mission"] = mission::mission_summary_to_json(*mission);
  return j;
}

RunSession::RunSession(RunSettings settings) : settings_(std::move(settings)) {
  const mission::RunOverrides& o = settings_.overrides;
  try {
    run_ = std::make_unique<mission::ScenarioRun>(settings_.scenario, o);
  } catch (const LoadError& e) {
    throw SetupError("cannot load scenario '" + settings_.scenario + "'", {e.what()});
  } catch (const std::invalid_argument& e) {  // an override out of its bounds
    throw SetupError(e.what());
  }
  sim::Simulation& sim = run_->simulation();
  try {
    if (!settings_.trace_path.empty()) {
      trace_ = std::make_unique<sim::TraceWriter>(settings_.trace_path, sim);
    }
    if (!settings_.csv_path.empty()) {
      csv_ = std::make_unique<sim::CsvWriter>(settings_.csv_path, sim);
    }
  } catch (const std::runtime_error& e) {
    throw SetupError(e.what(), formatted(warnings()));
  }
  if (!settings_.summary_path.empty()) {
    std::ofstream probe(settings_.summary_path, std::ios::app);
    if (!probe) {
      throw SetupError("cannot write summary file '" + settings_.summary_path + "'",
                       formatted(warnings()));
    }
  }
  sim.add_observer(&counter_);
  if (trace_) sim.add_observer(trace_.get());
  if (csv_) sim.add_observer(csv_.get());
  for (const OutputFactory& make : settings_.outputs) {
    try {
      add_output(make(sim));
    } catch (const SetupError& e) {
      std::vector<std::string> lines = formatted(warnings());
      lines.insert(lines.end(), e.diagnostics().begin(), e.diagnostics().end());
      throw SetupError(e.what(), std::move(lines));
    }
  }
}

RunSession::~RunSession() = default;

const std::vector<Diagnostic>& RunSession::warnings() const {
  return run_->scenario().scenario.warnings;
}

void RunSession::add_observer(sim::StepObserver* observer) {
  run_->add_observer(observer);
}

void RunSession::add_output(std::unique_ptr<RunOutput> output) {
  run_->add_observer(output.get());
  outputs_.push_back(std::move(output));
}

bool RunSession::outputs_done() const {
  if (outputs_.empty()) return false;
  for (const auto& out : outputs_) {
    if (!out->done()) return false;
  }
  return true;
}

void RunSession::report_progress(const JobControl& control) {
  if (!control.progress) return;
  for (const auto& out : outputs_) {
    if (const std::optional<Progress> p = out->progress()) {
      control.progress(*p);
      return;
    }
  }
  const sim::Simulation& sim = run_->simulation();
  control.progress({sim.time_s(), sim.scenario().sim.duration_s});
}

const RunResult& RunSession::run(const JobControl& control) {
  if (ran_) throw std::logic_error("RunSession::run called twice");
  ran_ = true;
  sim::Simulation& sim = run_->simulation();
  RunResult& r = result_;
  const auto start = std::chrono::steady_clock::now();
  try {
    bool stopped = false;
    while (!run_->finished()) {
      if (control.stop_requested()) {
        stopped = true;
        break;
      }
      sim.step();
      if (settings_.stop_when_outputs_done && outputs_done()) break;
      if ((sim.tick() & 0xff) == 0) report_progress(control);
    }
    if (stopped) {
      r.end = {sim::EndKind::kInterrupted};
      r.exit_status = exit_status::kInterrupted;
    } else {
      r.end = run_->end_reason();
    }
  } catch (const physics::PhysicsError& e) {
    r.end = sim::EndReason::failed(e.what());
    control.error(e.what());
    r.exit_status = exit_status::kPhysicsDiverged;
  } catch (const OutputError& e) {
    r.end = sim::EndReason::failed(e.what());
    control.error(e.what());
    r.exit_status = exit_status::kBadInput;
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Everything recorded so far is kept, however the run ended; a failure here fails a run that
  // was going to succeed.
  const auto fail = [&](const std::string& what) {
    control.error(what);
    if (r.exit_status == exit_status::kOk) r.exit_status = exit_status::kBadInput;
  };
  try {
    if (trace_) trace_->finish(sim, r.end.text());
    if (csv_) csv_->finish(sim);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  for (const auto& out : outputs_) {
    try {
      out->finish(sim, r.end, r.exit_status == exit_status::kOk);
    } catch (const OutputError& e) {
      fail(e.what());
    }
    if (const std::string note = out->end_note(r.end); !note.empty()) control.error(note);
  }

  // Summarised once: the JSON and the terminal table are two views of the same figures.
  const sim::RunSummary summary =
      sim::summarize(sim, r.wall_time_s, r.end.text(), counter_.counts());
  std::optional<mission::MissionStats> mission_stats;
  if (const mission::MissionRun* m = run_->mission()) mission_stats = m->stats();
  r.summary = summary_json(summary, mission_stats);
  if (!settings_.summary_path.empty()) {
    std::ofstream out(settings_.summary_path, std::ios::trunc);
    out << r.summary.dump(2) << "\n";
    if (!out) fail("writing summary file '" + settings_.summary_path + "' failed");
  }
  r.summary_text = sim::summary_text(summary);
  if (mission_stats) r.summary_text += mission::mission_summary_text(*mission_stats);
  if (r.exit_status == exit_status::kInterrupted) {
    control.error("interrupted at t=" + std::to_string(sim.time_s()) + " s; outputs kept");
  }
  return r;
}

RunResult run_session(RunSettings settings, const JobControl& control) {
  std::unique_ptr<RunSession> session;
  try {
    session = std::make_unique<RunSession>(std::move(settings));
  } catch (const SetupError& e) {
    for (const std::string& line : e.diagnostics()) control.diagnostic(line);
    control.error(e.what());
    RunResult failed;
    failed.exit_status = exit_status::kBadInput;
    return failed;
  }
  for (const Diagnostic& w : session->warnings()) control.diagnostic(w.format());
  return session->run(control);
}

}  // namespace flotilla::session

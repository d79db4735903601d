// One run of a scenario file, with or without a mission: loads it (overrides applied), builds the
// Simulation and, when the scenario has a `mission:` section, the MissionRun that drives it. The
// CLI, the tests and the benchmarks run it through session::RunSession, which adds the outputs.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "engine/mission/mission_loader.h"
#include "engine/mission/mission_run.h"
#include "engine/sim/end_reason.h"
#include "engine/sim/simulation.h"

namespace flotilla::mission {

struct RunOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;  // (0, world::kMaxDuration_s]: see duration_override_problem
  std::optional<world::Fidelity> fidelity;
  world::ScenarioOverrides set;  // `--set key.path=value`: above the scenario's own layers
};

class ScenarioRun {
 public:
  // Throws LoadError (scenario, mission, plans or boat models) and std::invalid_argument for a
  // bad override.
  explicit ScenarioRun(const std::string& path, const RunOverrides& overrides = {});
  ~ScenarioRun();
  ScenarioRun(const ScenarioRun&) = delete;
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  const MissionScenario& scenario() const { return *scenario_; }
  sim::Simulation& simulation() { return *sim_; }
  const sim::Simulation& simulation() const { return *sim_; }
  // The mission layer (null for a scenario without a `mission:` section).
  MissionRun* mission() { return mission_.get(); }
  const MissionRun* mission() const { return mission_.get(); }

  void add_observer(sim::StepObserver* observer) { sim_->add_observer(observer); }
  // The duration is reached, the scenario's stop-when-idle holds, the plan completed and the
  // mission ends with it (end_when_complete), a boat ran flat away from a station (the plan
  // can no longer complete: the run ends "stranded"), or a boat capsized or ran aground (once the
  // plan has heard of it: the run ends "boat_lost").
  bool finished() const;
  void step() { sim_->step(); }
  // Steps until finished(); returns the end reason (see end_reason()). Nothing is recorded: a run
  // with outputs, a stop request or a summary is a session::RunSession.
  sim::EndReason run_to_end();
  // kPlanCompleted, kStranded, kBoatLost, kIdle or kDuration (for a run that finished).
  sim::EndReason end_reason() const;

 private:
  void build(const RunOverrides& overrides);

  std::unique_ptr<MissionScenario> scenario_;
  std::unique_ptr<sim::Simulation> sim_;
  std::unique_ptr<MissionRun> mission_;
};

}  // namespace flotilla::mission

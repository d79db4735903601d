// ScenarioRun: load, apply the overrides, build the loop and the mission layer, step to the end.
#include "engine/mission/scenario_run.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

#include "engine/mission/battery_reserve.h"
#include "engine/sim/scenario_setup.h"
#include "engine/world/sim_limits.h"

namespace flotilla::mission {
namespace {

// mission.battery (every boat) and mission.battery.boats.<name> over each boat's model battery.
void apply_battery_overrides(const MissionSpec& m, const world::ScenarioSpec& s,
                             std::vector<std::shared_ptr<const model::BoatModel>>& models) {
  for (std::size_t i = 0; i < models.size() && i < s.boats.size(); ++i) {
    const BatteryOverride* o = &m.battery;
    for (const auto& [name, boat] : m.boat_batteries) {
      if (name == s.boats[i].name) o = &boat;
    }
    if (!o->capacity && !o->units_per_m && !o->interval_s && !o->noise && !o->low_fraction &&
        !o->critical_fraction) {
      continue;
    }
    auto copy = std::make_shared<model::BoatModel>(*models[i]);
    model::BatteryParams& b = copy->battery;
    b.capacity = o->capacity.value_or(b.capacity);
    b.units_per_m = o->units_per_m.value_or(b.units_per_m);
    b.interval_s = o->interval_s.value_or(b.interval_s);
    b.noise = o->noise.value_or(b.noise);
    b.low_fraction = o->low_fraction.value_or(b.low_fraction);
    b.critical_fraction = o->critical_fraction.value_or(b.critical_fraction);
    // A critical level above the model's low level moves the low level up with it.
    b.low_fraction = std::max(b.low_fraction, b.critical_fraction);
    models[i] = std::move(copy);
  }
}

}  // namespace

ScenarioRun::ScenarioRun(const std::string& path, const RunOverrides& overrides)
    : scenario_(std::make_unique<MissionScenario>(
          load_mission_scenario(path, overrides.seed, overrides.set))) {
  build(overrides);
}

ScenarioRun::~ScenarioRun() = default;

void ScenarioRun::build(const RunOverrides& o) {
  world::ScenarioSpec& s = scenario_->scenario;  // the loader applied the seed
  if (o.duration_s) {
    const std::string problem = world::duration_override_problem(*o.duration_s);
    if (!problem.empty()) throw std::invalid_argument(problem);
    s.sim.duration_s = *o.duration_s;
  }
  if (o.fidelity && *o.fidelity != s.sim.fidelity) {
    s.sim.fidelity = *o.fidelity;
    s.sim.dt_s = sim::default_dt_s(*o.fidelity);
  }
  std::vector<std::shared_ptr<const model::BoatModel>> models = sim::load_boat_models(s);
  if (scenario_->mission) apply_battery_overrides(*scenario_->mission, s, models);
  sim_ = std::make_unique<sim::Simulation>(s, models);
  if (scenario_->mission) {
    mission_ = std::make_unique<MissionRun>(*sim_, *scenario_);
    for (Diagnostic& d :
         check_battery_reserve(*scenario_->mission, s, models, mission_->planner())) {
      s.warnings.push_back(std::move(d));
    }
  }
}

bool ScenarioRun::finished() const {
  if (sim_->finished()) return true;
  if (mission_ && mission_->stranded() && !mission_->plan_completed()) return true;
  if (mission_ && mission_->boat_lost() && !mission_->plan_completed()) return true;
  return mission_ && mission_->plan_completed() && scenario_->mission->end_when_complete;
}

sim::EndReason ScenarioRun::run_to_end() {
  while (!finished()) sim_->step();
  return end_reason();
}

sim::EndReason ScenarioRun::end_reason() const {
  if (mission_ && mission_->plan_completed() && scenario_->mission->end_when_complete &&
      sim_->tick() < sim_->duration_ticks()) {
    return {sim::EndKind::kPlanCompleted};
  }
  if (mission_ && mission_->stranded() && !mission_->plan_completed()) {
    return sim::EndReason::stranded(mission_->stranded_text());
  }
  if (mission_ && mission_->boat_lost() && !mission_->plan_completed()) {
    return sim::EndReason::boat_lost(mission_->lost_text());
  }
  if (sim_->tick() < sim_->duration_ticks()) return {sim::EndKind::kIdle};
  return {sim::EndKind::kDuration};
}

}  // namespace flotilla::mission

// MissionRun: the trace records of the plans (status, marking) and of the boats (mission state),
// and the figures of the run summary.
#include <algorithm>
#include <map>

#include "engine/mission/mission_run.h"

namespace flotilla::mission {

void MissionRun::record_plan_status(const PlanRun& run, sim::PlanRunStatus status) {
  record(sim::PlanStatusChanged{run.runtime->library().root().name, status});
}

void MissionRun::record_plan_state() {
  if (!marking_dirty_) return;
  marking_dirty_ = false;
  std::map<std::string, int> all;
  for (int r = 0; r < runs_.size(); ++r) {
    for (const auto& [place, n] : runs_.marking(RunIndex{r})) all[place] += n;
  }
  std::vector<std::pair<std::string, int>> now(all.begin(), all.end());
  if (now == last_marking_) return;
  last_marking_ = now;
  record(sim::PlanMarking{std::move(now)});
}

sim::BoatMissionState MissionRun::mission_state(BoatIndex b) const {
  using State = sim::BoatMissionState;
  const Order& o = boat(b).proxy.order();
  const sim::ControlMode mode = sim_.controller(b.value).mode();
  const bool swapping =
      std::any_of(swaps_.begin(), swaps_.end(), [&](const PendingSwap& s) { return s.boat == b; });
  const bool assemble = o.plan == "assemble";
  const bool recharge = o.plan == "recharge";
  const bool traverse = o.plan.find("traverse") != std::string::npos;
  if (lost(b)) return boat(b).lost == "grounded" ? State::kAground : State::kCapsized;
  if (completed_at_s_) return State::kDone;
  if (swapping) return State::kRecharging;
  if (o.kind == OrderKind::kStopped) return State::kWaiting;  // holding where the abort left it
  if (mode == sim::ControlMode::kStationKeep) {
    return assemble ? State::kWaiting : recharge ? State::kRecharging : State::kHolding;
  }
  if (mode == sim::ControlMode::kPath || mode == sim::ControlMode::kGoto) {
    return assemble   ? State::kAssembling
           : recharge ? State::kRecharging
           : traverse ? State::kTraversing
                      : State::kVisiting;
  }
  if (o.kind == OrderKind::kStopped || assemble || recharge || traverse) return State::kWaiting;
  return State::kIdle;
}

void MissionRun::record_boat_states() {
  for (BoatIndex b : joined_) {
    const sim::BoatMissionState state = mission_state(b);
    BoatMission& m = mission_of(b);
    if (m.recorded_state == state) continue;
    m.recorded_state = state;
    record(sim::BoatStateChanged{boat_name(b), state});
  }
}

MissionStats MissionRun::stats() const {
  MissionStats s;
  const PlanRun& main = runs_.at(kMainRun);
  s.plan = main.runtime->library().root().name;
  s.execution = to_string(spec_.execution);
  s.plan_completed = completed_at_s_.has_value();
  s.completion_time_s = completed_at_s_;
  s.locations = static_cast<int>(visit_counts_.size());
  for (int c : visit_counts_) s.locations_visited += c > 0 ? 1 : 0;
  s.operator_clicks = operator_->clicks();
  s.clicks_by_action = operator_->clicks_by_action();
  s.alarms = operator_->alarms_raised();
  s.plan_starts = plan_starts_;
  s.pullouts_begun = operator_->pullouts_begun();
  s.danger_incidents = operator_->danger_incidents();
  s.max_inside = operator_->max_inside();
  s.inside_at_intervention = operator_->inside_at_intervention();
  for (BoatIndex b : stranded_) s.stranded_boats.push_back(boat_name(b));
  for (BoatIndex b : lost_) s.lost_boats.push_back(boat_name(b));
  if (help_desk_) s.help_queue = help_desk_->stats();
  for (int b = 0; b < boat_count(); ++b) {
    const BoatMission& m = boat(BoatIndex{b});
    BoatMissionStats bs;
    bs.name = boat_name(BoatIndex{b});
    bs.locations_visited = static_cast<int>(m.visits.size());
    bs.idle_s = m.idle_s;
    bs.recharges = m.recharges;
    bs.stranded = m.stranded;
    bs.lost = m.lost;
    s.recharges += m.recharges;
    s.boats.push_back(std::move(bs));
  }
  if (main.mission != 0) {
    // The root instance's places, whatever its status (the final marking of the plan).
    const spn::InstanceState& st = main.runtime->instance(main.mission);
    const spn::PlanModel& plan = main.runtime->library().root();
    for (std::size_t p = 0; p < st.places.size(); ++p) {
      if (st.places[p].tokens.empty()) continue;
      s.final_marking.emplace_back(plan.places[p].name,
                                   main.runtime->marking_text(main.mission, plan.places[p].name));
    }
  }
  return s;
}

}  // namespace flotilla::mission

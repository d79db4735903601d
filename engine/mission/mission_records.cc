// MissionRun: the trace records of the plans (marking) and of the boats (mission state), and the
// figures of the run summary.
#include <functional>

#include "engine/mission/mission_run.h"

namespace flotilla::mission {

std::vector<std::pair<std::string, int>> MissionRun::marking(const PlanRun& run) const {
  std::map<std::string, int> counts;
  if (run.mission == 0) return {};
  const spn::Runtime& rt = *run.runtime;
  std::function<void(spn::InstanceId)> visit = [&](spn::InstanceId id) {
    const spn::InstanceState& s = rt.instance(id);
    if (s.status != spn::InstanceStatus::kRunning) return;
    const spn::PlanModel& plan = rt.library().plans[static_cast<std::size_t>(s.plan)];
    for (std::size_t p = 0; p < s.places.size(); ++p) {
      if (s.places[p].tokens.empty()) continue;
      counts[plan.name + "/" + plan.places[p].name] += static_cast<int>(s.places[p].tokens.size());
    }
    for (spn::InstanceId child : rt.children(id)) visit(child);
  };
  visit(run.mission);
  return {counts.begin(), counts.end()};
}

void MissionRun::record_plan_status(const PlanRun& run, double status) {
  sim::TraceMissionEvent e;
  e.kind = "plan_status";
  e.detail = run.runtime->library().root().name;
  e.value = status;
  record(std::move(e));
}

void MissionRun::record_plan_state() {
  if (!marking_dirty_) return;
  marking_dirty_ = false;
  std::map<std::string, int> all;
  for (const auto& run : runs_) {
    for (const auto& [place, n] : marking(*run)) all[place] += n;
  }
  std::vector<std::pair<std::string, int>> now(all.begin(), all.end());
  if (now == last_marking_) return;
  last_marking_ = now;
  sim::TraceMissionEvent e;
  e.kind = "plan_marking";
  e.places = std::move(now);
  record(std::move(e));
}

void MissionRun::record_boat_states() {
  for (int b : joined_) {
    const auto i = static_cast<std::size_t>(b);
    const Order& o = proxies_[i].order();
    const sim::ControlMode mode = sim_.controller(b).mode();
    const bool swapping = std::any_of(swaps_.begin(), swaps_.end(),
                                      [&](const PendingSwap& s) { return s.boat == b; });
    std::string state = "idle";
    const bool assemble = o.plan == "assemble";
    const bool recharge = o.plan == "recharge";
    const bool traverse = o.plan.find("traverse") != std::string::npos;
    if (completed_at_s_) {
      state = "done";
    } else if (swapping) {
      state = "recharging";
    } else if (mode == sim::ControlMode::kStationKeep) {
      state = assemble ? "waiting" : recharge ? "recharging" : "holding";
    } else if (mode == sim::ControlMode::kPath || mode == sim::ControlMode::kGoto) {
      state = assemble   ? "assembling"
              : recharge ? "recharging"
              : traverse ? "traversing"
                         : "visiting";
    } else if (o.kind == OrderKind::kStopped || assemble || recharge || traverse) {
      state = "waiting";
    }
    if (state == boat_state_[i]) continue;
    boat_state_[i] = state;
    sim::TraceMissionEvent e;
    e.kind = "boat_state";
    e.boat = sim_.boat_name(b);
    e.detail = state;
    record(std::move(e));
  }
}

MissionStats MissionRun::stats() const {
  MissionStats s;
  s.plan = runs_.front()->runtime->library().root().name;
  s.execution = to_string(spec_.execution);
  s.plan_completed = completed_at_s_.has_value();
  s.completion_time_s = completed_at_s_.value_or(0.0);
  s.locations = static_cast<int>(visit_counts_.size());
  for (int c : visit_counts_) s.locations_visited += c > 0 ? 1 : 0;
  s.operator_clicks = operator_->clicks();
  s.clicks_by_action = operator_->clicks_by_action();
  s.alarms = operator_->alarms_raised();
  s.plan_starts = plan_starts_;
  for (int b = 0; b < sim_.boat_count(); ++b) {
    const auto i = static_cast<std::size_t>(b);
    BoatMissionStats bs;
    bs.name = sim_.boat_name(b);
    bs.locations_visited = static_cast<int>(visits_by_boat_[i].size());
    bs.idle_s = idle_s_[i];
    bs.recharges = recharges_[i];
    s.recharges += recharges_[i];
    s.boats.push_back(std::move(bs));
  }
  const PlanRun& main = *runs_.front();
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

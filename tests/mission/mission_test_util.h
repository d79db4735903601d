// Shared helpers of the mission tests: scenario paths, a recorder of mission records, and the
// planned assignment of a finished run.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/mission/scenario_run.h"
#include "engine/sim/simulation.h"

namespace flotilla::mission::testing {

inline std::string data_path(const std::string& name) {
  return std::string(FLOTILLA_SOURCE_DIR) + "/tests/mission/data/" + name;
}

// Keeps every mission record of the run (the trace's `mission` lines).
class MissionRecorder : public sim::StepObserver {
 public:
  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& /*events*/) override {
    const auto& m = sim.last_mission_events();
    records.insert(records.end(), m.begin(), m.end());
  }
  std::vector<sim::TraceMissionEvent> of_kind(const std::string& kind) const {
    std::vector<sim::TraceMissionEvent> out;
    for (const auto& r : records) {
      if (r.kind == kind) out.push_back(r);
    }
    return out;
  }
  // Time of the first record of `kind` (and detail, if given); -1 when none.
  double first_time(const std::string& kind, const std::string& detail = "") const {
    for (const auto& r : records) {
      if (r.kind == kind && (detail.empty() || r.detail == detail)) return r.time_s;
    }
    return -1.0;
  }
  std::vector<sim::TraceMissionEvent> records;
};

// The locations (indices into the mission's list) the allocation service gave each boat, read
// from the plan's `assignment` variable (by boat index).
inline std::vector<std::set<int>> assignment_by_boat(const MissionRun& run, int boats) {
  const spn::Runtime& rt = run.main_runtime();
  const spn::Value& v = rt.variable(run.main_mission(), "assignment");
  std::vector<std::set<int>> out(static_cast<std::size_t>(boats));
  for (const auto& [proxy, points] : v.as_proxy_paths()) {
    const int boat = run.boat_of(0, proxy);
    for (const spn::Point& p : points) {
      out[static_cast<std::size_t>(boat)].insert(run.locations().find(Vec2(p.x, p.y)));
    }
  }
  return out;
}

// The locations each boat visited, as sets (by boat index).
inline std::vector<std::set<int>> visited_by_boat(const MissionRun& run) {
  std::vector<std::set<int>> out;
  for (const auto& v : run.visits_by_boat()) out.emplace_back(v.begin(), v.end());
  return out;
}

}  // namespace flotilla::mission::testing

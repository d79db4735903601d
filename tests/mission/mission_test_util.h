// Shared helpers of the mission tests: scenario paths, a recorder of mission records, and the
// planned assignment of a finished run.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/mission/scenario_run.h"
#include "engine/sim/simulation.h"
#include "tests/support/source_paths.h"

namespace flotilla::mission::testing {

inline std::string data_path(const std::string& name) {
  return test_support::source_dir() + "/tests/mission/data/" + name;
}

// Keeps every mission record of the run (the trace's `mission` lines).
class MissionRecorder : public sim::StepObserver {
 public:
  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& /*events*/) override {
    const auto& m = sim.last_mission_records();
    records.insert(records.end(), m.begin(), m.end());
  }
  template <class T>
  struct Timed {
    double time_s;
    T record;
  };
  // The records with a payload of type T, in order.
  template <class T>
  std::vector<Timed<T>> of() const {
    std::vector<Timed<T>> out;
    for (const auto& r : records) {
      if (const T* p = r.get_if<T>()) out.push_back({r.time_s, *p});
    }
    return out;
  }
  // Time of the first operator action with this text ("trigger_interrupt:recharge"); -1 when none.
  double first_action(const std::string& text) const {
    for (const auto& a : of<sim::OperatorAction>()) {
      if (sim::action_text(a.record) == text) return a.time_s;
    }
    return -1.0;
  }
  // Time of the first incident_begin of `kind`; -1 when none.
  double first_incident(sim::IncidentKind kind) const {
    for (const auto& i : of<sim::IncidentBegin>()) {
      if (i.record.incident == kind) return i.time_s;
    }
    return -1.0;
  }
  std::vector<sim::MissionRecord> records;
};

// The locations (indices into the mission's list) the allocation service gave each boat, read
// from the plan's `assignment` variable (by boat index).
inline std::vector<std::set<int>> assignment_by_boat(const MissionRun& run, int boats) {
  const spn::Runtime& rt = run.main_runtime();
  const spn::Value& v = rt.variable(run.main_mission(), "assignment");
  std::vector<std::set<int>> out(static_cast<std::size_t>(boats));
  for (const auto& [proxy, points] : v.as_proxy_paths()) {
    const BoatIndex boat = run.boat_of(kMainRun, proxy).value();
    for (const spn::Point& p : points) {
      out[boat.slot()].insert(run.locations().find(Vec2(p.x, p.y)));
    }
  }
  return out;
}

// The locations each boat visited, as sets (by boat index).
inline std::vector<std::set<int>> visited_by_boat(const MissionRun& run) {
  std::vector<std::set<int>> out;
  for (int b = 0; b < run.boat_count(); ++b) {
    const std::vector<int>& v = run.boat(BoatIndex{b}).visits;
    out.emplace_back(v.begin(), v.end());
  }
  return out;
}

}  // namespace flotilla::mission::testing

// Issue 4, test 3: clv_dangerous_area with three boats entering the reed bed together. At no
// control tick do two boats move inside the area (the operator steps in at the control tick a
// second boat is seen inside), and the plan ends only when every boat has finished its path.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "engine/core/geometry.h"
#include "tests/mission/mission_test_util.h"
#include "tests/support/source_paths.h"

namespace flotilla::mission {
namespace {

using testing::data_path;
using testing::MissionRecorder;

// At every control tick: of the boats the operator saw inside the area (their positions when the
// mission hook ran), how many were moving after it acted (their controller modes during the
// following physics steps). The operator's reaction time is thus one control period (50 ms).
class AreaWatch : public sim::StepObserver {
 public:
  explicit AreaWatch(Polygon area) : area_(std::move(area)) {}
  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& /*events*/) override {
    const int n = sim.boat_count();
    if (sim.tick() % sim.control_divisor() == 0) {  // the state the next hook sees
      seen_inside_.assign(static_cast<std::size_t>(n), 0);
      for (int b = 0; b < n; ++b) {
        if (contains(area_, sim.kinematics(b).position_m.head<2>())) {
          seen_inside_[static_cast<std::size_t>(b)] = 1;
          entered.insert(b);
        }
      }
      return;
    }
    if ((sim.tick() - 1) % sim.control_divisor() != 0 || seen_inside_.empty()) return;
    int moving = 0;  // the hook ran at the start of this tick
    for (int b = 0; b < n; ++b) {
      if (!seen_inside_[static_cast<std::size_t>(b)]) continue;
      const sim::ControlMode m = sim.controller(b).mode();
      if (m == sim::ControlMode::kPath || m == sim::ControlMode::kGoto) ++moving;
    }
    if (moving > max_moving) {
      max_moving = moving;
      at_s = sim.time_s();
    }
  }
  int max_moving = 0;
  double at_s = 0.0;
  std::set<int> entered;

 private:
  Polygon area_;
  std::vector<char> seen_inside_;
};

TEST(MissionDanger, OneBoatAtATimeMovesInsideAndThePlanWaitsForAll) {
  ScenarioRun run(data_path("strait_danger.yaml"));
  MissionRecorder rec;
  run.add_observer(&rec);
  sim::Simulation& sim = run.simulation();
  Polygon reeds;
  for (const auto& a : sim.scenario().world.areas) {
    if (a.name == "reeds") reeds = a.polygon;
  }
  AreaWatch watch(reeds);
  run.add_observer(&watch);
  MissionRun& mission = *run.mission();
  run.run_to_end();
  ASSERT_TRUE(mission.plan_completed()) << "ended at " << sim.time_s() << " s";

  EXPECT_EQ(watch.entered.size(), 3u) << "all three boats should cross the reed bed";
  EXPECT_LE(watch.max_moving, 1) << watch.max_moving << " boats moving inside at " << watch.at_s
                                 << " s";
  EXPECT_GE(rec.first_incident(sim::IncidentKind::kDangerousArea), 0.0);
  EXPECT_GE(rec.first_action("trigger_interrupt:dangerous_area"), 0.0);

  // The plan ends after the last visit, with every boat's token in the end place.
  double last_visit = 0.0;
  for (const auto& r : rec.of<sim::LocationVisited>()) last_visit = std::max(last_visit, r.time_s);
  EXPECT_GE(mission.stats().completion_time_s.value_or(-1.0), last_visit);
  const spn::Runtime& rt = mission.main_runtime();
  int in_end = 0;
  for (const spn::Token& t : rt.tokens(mission.main_mission(), "end")) {
    in_end += t.kind == spn::TokenKind::kProxy ? 1 : 0;
  }
  EXPECT_EQ(in_end, 3);
  for (std::size_t i = 0; i < mission.visit_counts().size(); ++i) {
    EXPECT_EQ(mission.visit_counts()[i], 1) << "location " << i;
  }
}

TEST(MissionDanger, ABoatInsideWhosePathIsDoneLetsTheStandardTraverseGoOn) {
  // The standard model's traverse plan, started at the incident, tells the boats inside to resume
  // their paths one at a time. A boat that had finished its path there (holding at its last
  // point) answers "path completed" at once, while the new run is still starting. That answer
  // used to be dropped (the run did not count as running before start() returned): the plan waited
  // for the boat for ever and the run went on to its 3600 s with 22 of 30 locations visited.
  // experiments/scenarios/danger_passage_b5.yaml, seed 2, 30 locations, 3 boats inside.
  RunOverrides o;
  o.seed = 2;
  o.set.add_assignment("mission.locations.random=30");
  o.set.add_assignment("mission.incidents.dangerous_area.boats_inside=3");
  o.set.add_assignment("mission.plan=" + test_support::source_dir() + "/plans/clv_standard.yaml");
  o.set.add_assignment("mission.execution=standard");
  ScenarioRun run(test_support::source_dir() + "/experiments/scenarios/danger_passage_b5.yaml", o);
  MissionRecorder rec;
  run.add_observer(&rec);
  const sim::EndReason end = run.run_to_end();
  // The case is the one described: when the incident began a boat had finished its path.
  const double incident_s = rec.first_incident(sim::IncidentKind::kDangerousArea);
  ASSERT_GE(incident_s, 0.0) << "no dangerous-area incident";
  std::map<std::string, sim::BoatMissionState> state;
  for (const auto& c : rec.of<sim::BoatStateChanged>()) {
    if (c.time_s < incident_s) state[c.record.boat] = c.record.state;
  }
  const MissionStats s = run.mission()->stats();
  ASSERT_FALSE(s.inside_at_intervention.empty());
  ASSERT_EQ(s.inside_at_intervention.front(), 3);
  int holding = 0;
  for (const auto& [boat, st] : state) holding += st == sim::BoatMissionState::kHolding;
  ASSERT_GE(holding, 1) << "no boat had finished its path when the incident began";
  EXPECT_EQ(end.text(), "plan_completed");
  EXPECT_EQ(s.locations_visited, 30);
}

}  // namespace
}  // namespace flotilla::mission

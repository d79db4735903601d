// Issue 4, test 2: clv_interrupts with a battery pull-out on the physics. Only the low boat leaves
// for the dock; while it is away and recharging the other boats keep visiting their locations; it
// comes back and finishes its own. Boats going critical at the same tick each go to their own dock.
#include <gtest/gtest.h>

#include "tests/mission/mission_test_util.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::mission {
namespace {

using testing::data_path;
using testing::MissionRecorder;

TEST(MissionPullout, OnlyTheLowBoatLeavesAndTheOthersKeepVisiting) {
  ScenarioRun run(data_path("lake_pullout.yaml"));
  MissionRecorder rec;
  run.add_observer(&rec);
  MissionRun& mission = *run.mission();
  sim::Simulation& sim = run.simulation();
  const int boats = sim.boat_count();
  const int low = sim.boat_index("bravo");
  const Vec2 dock = sim.scenario().world.recharge_stations.front().position_m;
  double closest_to_dock = 1e9;
  while (!run.finished()) {
    run.step();
    const Vec2 here = sim.kinematics(low).position_m.head<2>();
    closest_to_dock = std::min(closest_to_dock, (here - dock).norm());
  }
  ASSERT_TRUE(mission.plan_completed()) << "ended at " << sim.time_s() << " s";

  // The interrupt: triggered for bravo alone; its end is the recharged battery.
  double t_trigger = -1.0;
  for (const auto& r : rec.of<sim::OperatorAction>()) {
    if (sim::action_text(r.record) == "trigger_interrupt:recharge") {
      EXPECT_EQ(r.record.boat, "bravo");
      if (t_trigger < 0.0) t_trigger = r.time_s;
    }
  }
  ASSERT_GT(t_trigger, 0.0) << "bravo's battery never reached its critical level";
  double t_recharged = -1.0;
  for (const auto& r : rec.of<sim::IncidentEnd>()) {
    if (r.record.incident == sim::IncidentKind::kBatteryPullout && t_recharged < 0.0) {
      t_recharged = r.time_s;
    }
  }
  ASSERT_GT(t_recharged, t_trigger);
  EXPECT_LT(closest_to_dock, 4.0) << "bravo should reach the dock";

  // During the interrupt only the others visit locations; bravo visits some after it.
  int others_during = 0, low_during = 0, low_after = 0;
  for (const auto& r : rec.of<sim::LocationVisited>()) {
    const bool during = r.time_s > t_trigger && r.time_s < t_recharged;
    if (r.record.boat == "bravo") {
      low_during += during ? 1 : 0;
      low_after += r.time_s >= t_recharged ? 1 : 0;
    } else {
      others_during += during ? 1 : 0;
    }
  }
  EXPECT_GT(others_during, 0) << "the other boats should keep visiting while bravo recharges";
  EXPECT_EQ(low_during, 0);
  EXPECT_GT(low_after, 0) << "bravo should come back and finish its own locations";

  const MissionStats stats = mission.stats();
  for (const BoatMissionStats& b : stats.boats) {
    EXPECT_EQ(b.recharges, b.name == "bravo" ? 1 : 0) << b.name;
  }
  for (const auto& r : rec.of<sim::BoatStateChanged>()) {
    if (r.record.state == sim::BoatMissionState::kRecharging) {
      EXPECT_EQ(r.record.boat, "bravo");
    }
  }
  // Nothing lost, nothing reassigned.
  for (std::size_t i = 0; i < mission.visit_counts().size(); ++i) {
    EXPECT_EQ(mission.visit_counts()[i], 1) << "location " << i;
  }
  const auto allocated = testing::assignment_by_boat(mission, boats);
  const auto visited = testing::visited_by_boat(mission);
  for (int b = 0; b < boats; ++b) {
    EXPECT_EQ(visited[static_cast<std::size_t>(b)], allocated[static_cast<std::size_t>(b)])
        << sim.boat_name(b);
  }
}

}  // namespace
}  // namespace flotilla::mission

namespace flotilla::mission {
namespace {

// Two boats whose batteries go critical at the same tick (critical level 99.95%: at the first
// interval), each 40 m from its own dock at opposite corners, each with a location of its own: each
// goes to its own nearest dock. (Before the fix, both went to the station set last: the interrupt
// plans pass it through the run's one global `recharge_station`.)
TEST(MissionPullout, BoatsCriticalAtTheSameTickGoToTheirOwnNearestDock) {
  test_support::TempDir dir("flotilla-pullout");
  const std::string& root = test_support::source_dir();
  const std::string model = root + "/models/airboat/airboat.urdf";
  std::string text =
      "format: flotilla-scenario/1\n"
      "world:\n"
      "  water: [[0, 0], [240, 0], [240, 240], [0, 240]]\n"
      "  recharge_stations: [{name: sw, position: [20, 20]}, {name: ne, position: [220, 220]}]\n"
      "  locations: [[60, 60], [180, 180]]\n"
      "boats: [{name: a, model: ";
  text += model;
  text += ", position: [60, 20]},\n        {name: b, model: ";
  text += model;
  text += ", position: [180, 220], yaw_deg: 180}]\n";
  text += "sim: {fidelity: planar, duration_s: 80}\n";
  text += "mission:\n  plan: ";
  text += root;
  text += "/plans/clv_interrupts.yaml\n";
  text +=
      "  battery: {capacity: 1000, units_per_m: 1, critical_fraction: 0.9995, low_fraction: "
      "0.9995}\n";
  text += "  incidents: {battery_pullout: {swap_time_s: 100}}\n";
  ScenarioRun run(dir.write("s.yaml", text));
  sim::Simulation& sim = run.simulation();
  while (!run.finished()) run.step();
  const Vec2 a = sim.kinematics(sim.boat_index("a")).position_m.head<2>();
  const Vec2 b = sim.kinematics(sim.boat_index("b")).position_m.head<2>();
  EXPECT_LT((a - Vec2(20, 20)).norm(), 10.0) << "a at " << a.transpose();
  EXPECT_LT((b - Vec2(220, 220)).norm(), 10.0) << "b at " << b.transpose();
  EXPECT_EQ(run.mission()->stats().pullouts_begun, 2);
}

}  // namespace
}  // namespace flotilla::mission

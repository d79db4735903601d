// Issue 4, test 1: clv_interrupts with a general alarm on the physics. Every boat goes to its own
// assembly point, waits there, resumes when the alarm is over, and every location is visited
// exactly once, by the boat it was allocated to (the interrupt loses and reassigns nothing).
#include <gtest/gtest.h>

#include "engine/planning/assembly_points.h"
#include "tests/mission/mission_test_util.h"

namespace flotilla::mission {
namespace {

using testing::data_path;
using testing::MissionRecorder;

TEST(MissionAlarm, BoatsAssembleWaitResumeAndVisitEveryLocationOnce) {
  ScenarioRun run(data_path("lake_alarm.yaml"));
  MissionRecorder rec;
  run.add_observer(&rec);
  MissionRun& mission = *run.mission();
  sim::Simulation& sim = run.simulation();
  const int boats = sim.boat_count();
  ASSERT_EQ(mission.simulated_operator().alarms().size(), 1u);
  const AlarmWindow alarm = mission.simulated_operator().alarms()[0];

  std::vector<Vec2> before_all_clear;
  std::vector<sim::ControlMode> modes;
  std::vector<int> visits_at_all_clear;
  while (!run.finished()) {
    run.step();
    if (before_all_clear.empty() && sim.time_s() >= alarm.end_s - 0.5) {
      for (int b = 0; b < boats; ++b) {
        before_all_clear.push_back(sim.kinematics(b).position_m.head<2>());
        modes.push_back(sim.controller(b).mode());
        visits_at_all_clear.push_back(static_cast<int>(mission.visits_by_boat()[b].size()));
      }
    }
  }
  ASSERT_TRUE(mission.plan_completed()) << "ended at " << sim.time_s() << " s";
  ASSERT_EQ(before_all_clear.size(), static_cast<std::size_t>(boats));

  // The operator triggered the interrupt when the alarm began and ended it when it was over.
  EXPECT_NEAR(rec.first_time("operator_action", "trigger_interrupt:manned_boat"), alarm.start_s,
              0.06);
  EXPECT_NEAR(rec.first_time("operator_action", "end_interrupt:manned_boat"), alarm.end_s, 0.06);

  // Each boat waits at a distinct safe point around the assembly point, holding station there.
  const Vec2 gather = sim.scenario().world.assembly_points.front().position_m;
  const auto points = planning::assembly_points(
      gather, boats, run.scenario().mission->assembly_spacing_m, mission.planner());
  std::set<int> used;
  for (int b = 0; b < boats; ++b) {
    int nearest = -1;
    double best = 1e9;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = (points[i] - before_all_clear[static_cast<std::size_t>(b)]).norm();
      if (d < best) {
        best = d;
        nearest = static_cast<int>(i);
      }
    }
    // Held within the plan's 5 m radius, plus up to 2 m while a correcting turn (about 6 m across
    // for this hull) swings it out in the lake's gusty wind.
    EXPECT_LT(best, 7.0) << sim.boat_name(b) << " is not at a safe point";
    EXPECT_TRUE(used.insert(nearest).second) << sim.boat_name(b) << " shares a safe point";
    EXPECT_EQ(modes[static_cast<std::size_t>(b)], sim::ControlMode::kStationKeep)
        << sim.boat_name(b);
  }

  // Every location exactly once; each boat visited exactly what it was allocated.
  for (std::size_t i = 0; i < mission.visit_counts().size(); ++i) {
    EXPECT_EQ(mission.visit_counts()[i], 1) << "location " << i;
  }
  const auto allocated = testing::assignment_by_boat(mission, boats);
  const auto visited = testing::visited_by_boat(mission);
  int resumed = 0;
  for (int b = 0; b < boats; ++b) {
    EXPECT_EQ(visited[static_cast<std::size_t>(b)], allocated[static_cast<std::size_t>(b)])
        << sim.boat_name(b);
    resumed += static_cast<int>(mission.visits_by_boat()[b].size()) -
               visits_at_all_clear[static_cast<std::size_t>(b)];
  }
  EXPECT_GT(resumed, 0) << "the alarm should interrupt the survey, not come after it";
  EXPECT_EQ(mission.stats().alarms, 1);
}

}  // namespace
}  // namespace flotilla::mission

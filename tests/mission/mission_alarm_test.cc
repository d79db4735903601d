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

  const Vec2 gather = sim.scenario().world.assembly_points.front().position_m;
  const MissionSpec& spec = *run.scenario().mission;
  const auto points =
      planning::assembly_points(gather, boats, spec.assembly_spacing_m, mission.planner());
  // Per boat: its safe point (where its assembly path ends), how close it came to it during the
  // alarm, and where it was when the all-clear came.
  std::vector<Vec2> safe(static_cast<std::size_t>(boats));
  std::vector<double> closest(static_cast<std::size_t>(boats), 1e9);
  std::vector<double> at_all_clear;
  std::vector<sim::ControlMode> modes;
  std::vector<int> visits_at_all_clear;
  while (!run.finished()) {
    run.step();
    const double t = sim.time_s();
    if (t > alarm.start_s + 1.0 && t < alarm.end_s) {
      for (int b = 0; b < boats; ++b) {
        const auto i = static_cast<std::size_t>(b);
        safe[i] = mission.proxy(BoatIndex{b}).last_path_end().value();
        const double d = (sim.kinematics(b).position_m.head<2>() - safe[i]).norm();
        closest[i] = std::min(closest[i], d);
      }
    }
    if (at_all_clear.empty() && t >= alarm.end_s - 0.5) {
      for (int b = 0; b < boats; ++b) {
        const Vec2 p = sim.kinematics(b).position_m.head<2>();
        at_all_clear.push_back((p - safe[static_cast<std::size_t>(b)]).norm());
        modes.push_back(sim.controller(b).mode());
        visits_at_all_clear.push_back(static_cast<int>(mission.boat(BoatIndex{b}).visits.size()));
      }
    }
  }
  ASSERT_TRUE(mission.plan_completed()) << "ended at " << sim.time_s() << " s";
  ASSERT_EQ(at_all_clear.size(), static_cast<std::size_t>(boats));

  // The operator triggered the interrupt when the alarm began and ended it when it was over.
  EXPECT_NEAR(rec.first_action("trigger_interrupt:manned_boat"), alarm.start_s, 0.06);
  EXPECT_NEAR(rec.first_action("end_interrupt:manned_boat"), alarm.end_s, 0.06);

  // Each boat was sent to its own safe point around the assembly point, reached it (within the
  // arrival radius) and was still holding station near it when the all-clear came: within the
  // assemble plan's 5 m hold radius plus what the hull drifts on while it turns back in the
  // lake's gusty wind (measured: up to 1.9 m beyond the radius).
  std::set<int> used;
  for (int b = 0; b < boats; ++b) {
    const auto i = static_cast<std::size_t>(b);
    int index = -1;
    for (std::size_t k = 0; k < points.size(); ++k) {
      if ((points[k] - safe[i]).norm() < 1e-6) index = static_cast<int>(k);
    }
    EXPECT_GE(index, 0) << sim.boat_name(b) << " was not sent to a safe point";
    EXPECT_TRUE(used.insert(index).second) << sim.boat_name(b) << " shares a safe point";
    EXPECT_LT(closest[i], spec.arrival_radius_m + 0.5) << sim.boat_name(b) << " never got there";
    EXPECT_LT(at_all_clear[i], 5.0 + 2.5) << sim.boat_name(b);
    EXPECT_EQ(modes[i], sim::ControlMode::kStationKeep) << sim.boat_name(b);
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
    resumed += static_cast<int>(mission.boat(BoatIndex{b}).visits.size()) -
               visits_at_all_clear[static_cast<std::size_t>(b)];
  }
  EXPECT_GT(resumed, 0) << "the alarm should interrupt the survey, not come after it";
  EXPECT_EQ(mission.stats().alarms, 1);
}

}  // namespace
}  // namespace flotilla::mission

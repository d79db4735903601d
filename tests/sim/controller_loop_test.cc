// Boat control in the loop: path following in a cross-current, station keeping, go-to, stop.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/sim/simulation.h"
#include "tests/sim/sim_fixtures.h"

namespace flotilla::sim {
namespace {

using testing::default_models;
using testing::open_scenario;
using testing::run_for;
using world::Fidelity;

class BothFidelities : public ::testing::TestWithParam<Fidelity> {};

// Test 7: every waypoint of a 10-point path is visited within the acceptance radius in a
// cross-current.
TEST_P(BothFidelities, PathFollowingVisitsEveryWaypointInCrossCurrent) {
  world::ScenarioSpec s = open_scenario(1, GetParam());
  s.world.current.field = world::UniformCurrent{{0.0, 0.25}};  // across the mostly-eastward path
  Simulation sim(s, default_models(s));
  std::vector<Vec2> path;
  for (int i = 1; i <= 10; ++i) path.push_back({15.0 * i, (i % 2 == 0) ? 8.0 : -8.0});
  const double radius = 2.0;
  sim.follow_path(0, path, 1.5, radius);
  std::vector<double> closest(path.size(), 1e9);
  bool completed = false;
  const Tick limit = static_cast<Tick>(300.0 / sim.dt_s());
  while (!completed && sim.tick() < limit) {
    sim.step();
    const Vec2 p = sim.kinematics(0).position_m.head<2>();
    for (std::size_t i = 0; i < path.size(); ++i)
      closest[i] = std::min(closest[i], (p - path[i]).norm());
    for (const SimEvent& e : sim.last_events()) completed |= e.kind == SimEventKind::kPathCompleted;
  }
  EXPECT_TRUE(completed) << "path not completed in 300 s";
  for (std::size_t i = 0; i < path.size(); ++i) EXPECT_LE(closest[i], radius) << "waypoint " << i;
  EXPECT_EQ(sim.stats(0).waypoints_reached, 10);
  EXPECT_EQ(sim.controller(0).mode(), ControlMode::kIdle);
}

INSTANTIATE_TEST_SUITE_P(Fidelity, BothFidelities,
                         ::testing::Values(Fidelity::kFull, Fidelity::kPlanar),
                         [](const auto& param_info) {
                           return param_info.param == Fidelity::kFull ? std::string("Full")
                                                                      : std::string("Planar");
                         });

// Test 8: station keeping holds the radius for 10 minutes in a 0.3 m/s current.
TEST(StationKeeping, StaysWithinRadiusForTenMinutesInCurrent) {
  world::ScenarioSpec s = open_scenario(1, Fidelity::kPlanar);
  s.world.current.field = world::UniformCurrent{{0.3, 0.0}};
  // Facing into the current, as a boat that has arrived at its station is. (Facing downstream the
  // first correction is a U-turn, about 6 m across for the default hull: wider than the radius.)
  s.boats[0].yaw_rad = M_PI;
  Simulation sim(s, default_models(s));
  const Vec2 station(0.0, 0.0);
  const double radius = 3.0;
  sim.station_keep(0, station, radius);
  double worst = 0.0;
  int engaged = 0;
  const Tick ticks = static_cast<Tick>(600.0 / sim.dt_s());
  for (Tick i = 0; i < ticks; ++i) {
    sim.step();
    worst = std::max(worst, (sim.kinematics(0).position_m.head<2>() - station).norm());
    for (const SimEvent& e : sim.last_events()) engaged += e.kind == SimEventKind::kStationEngaged;
  }
  EXPECT_LE(worst, radius);
  EXPECT_GE(engaged, 3) << "the current should push it out repeatedly (motors off in between)";
}

TEST(StationKeeping, FullFidelityHoldsTooForTenMinutes) {
  world::ScenarioSpec s = open_scenario(1, Fidelity::kFull);
  s.world.current.field = world::UniformCurrent{{0.0, -0.3}};
  s.boats[0].yaw_rad = M_PI / 2;  // into the current
  Simulation sim(s, default_models(s));
  const double radius = 3.0;
  sim.station_keep(0, {0.0, 0.0}, radius);
  double worst = 0.0;
  const Tick ticks = static_cast<Tick>(600.0 / sim.dt_s());
  for (Tick i = 0; i < ticks; ++i) {
    sim.step();
    worst = std::max(worst, sim.kinematics(0).position_m.head<2>().norm());
  }
  EXPECT_LE(worst, radius);
}

TEST(GoTo, ArrivesAndStops) {
  world::ScenarioSpec s = open_scenario(1, Fidelity::kPlanar);
  Simulation sim(s, default_models(s));
  sim.go_to(0, {-40.0, 30.0}, 1.5, 1.5);  // behind the boat: it must turn around
  bool reached = false;
  for (Tick i = 0; i < static_cast<Tick>(120.0 / sim.dt_s()) && !reached; ++i) {
    sim.step();
    for (const SimEvent& e : sim.last_events()) reached |= e.kind == SimEventKind::kGotoReached;
  }
  ASSERT_TRUE(reached);
  EXPECT_LE((sim.kinematics(0).position_m.head<2>() - Vec2(-40.0, 30.0)).norm(), 1.5);
  run_for(sim, 20.0);
  EXPECT_LT(sim.kinematics(0).ground_speed_mps(), 0.1);  // motors off, drag stops it
}

TEST(GoTo, WithHoldAtEndHoldsStationAtThePointInCurrent) {
  world::ScenarioSpec s = open_scenario(1, Fidelity::kPlanar);
  s.world.current.field = world::UniformCurrent{{0.0, 0.3}};
  Simulation sim(s, default_models(s));
  const Vec2 point(30.0, 0.0);
  sim.go_to(0, point);
  sim.hold_at_end(0);
  bool reached = false;
  for (Tick i = 0; i < static_cast<Tick>(120.0 / sim.dt_s()) && !reached; ++i) {
    sim.step();
    for (const SimEvent& e : sim.last_events()) reached |= e.kind == SimEventKind::kGotoReached;
  }
  ASSERT_TRUE(reached);
  EXPECT_EQ(sim.controller(0).mode(), ControlMode::kStationKeep);
  // Without the hold the 0.3 m/s current would carry it 90 m in these 300 s.
  const double radius = default_models(s).front()->control.station_radius_m;
  double worst_after_60s = 0.0;
  for (Tick i = 0; i < static_cast<Tick>(300.0 / sim.dt_s()); ++i) {
    sim.step();
    if (i * sim.dt_s() > 60.0) {
      worst_after_60s =
          std::max(worst_after_60s, (sim.kinematics(0).position_m.head<2>() - point).norm());
    }
  }
  EXPECT_EQ(sim.controller(0).mode(), ControlMode::kStationKeep);
  EXPECT_LE(worst_after_60s, radius);
}

TEST(Stop, KeepsTheRemainingPath) {
  world::ScenarioSpec s = open_scenario(1, Fidelity::kPlanar);
  Simulation sim(s, default_models(s));
  sim.follow_path(0, {{20, 0}, {40, 0}, {60, 0}, {80, 0}});
  bool first = false;
  while (!first) {
    sim.step();
    for (const SimEvent& e : sim.last_events()) first |= e.kind == SimEventKind::kWaypointReached;
  }
  sim.stop(0);
  const auto rest = sim.controller(0).remaining_path();
  ASSERT_EQ(rest.size(), 3u);
  EXPECT_EQ(rest.front(), Vec2(40, 0));
  run_for(sim, 15.0);
  EXPECT_LT(sim.kinematics(0).ground_speed_mps(), 0.1);
  sim.follow_path(0, rest);  // a resumed plan continues where it left off
  run_for(sim, 60.0);
  EXPECT_EQ(sim.stats(0).waypoints_reached, 4);
}

TEST(DifferentialLayout, FollowsAPath) {
  model::BoatModel twin = model::default_boat_model();
  twin.actuators.layout = model::ActuatorLayout::kDifferential;
  model::Fan left = twin.actuators.fans[0], right = left;
  left.position_m = {-0.4, 0.18, 0.25};
  right.position_m = {-0.4, -0.18, 0.25};
  left.diameter_m = right.diameter_m = 0.22;
  left.spin_direction = 1;
  right.spin_direction = -1;
  twin.actuators.fans = {left, right};
  world::ScenarioSpec s = open_scenario(1, Fidelity::kPlanar);
  Simulation sim(s, default_models(s, twin));
  // Fans 0.36 m apart turn the hull slowly (about 0.25 rad/s at most): a 30 m square at 1 m/s.
  sim.follow_path(0, {{30, 0}, {30, 30}, {0, 30}, {0, 0}}, 1.0, 3.0);
  run_for(sim, 240.0);
  EXPECT_EQ(sim.stats(0).waypoints_reached, 4);
  EXPECT_EQ(sim.controller(0).mode(), ControlMode::kIdle);
}

TEST(EmptyBattery, GivesZeroThrust) {
  model::BoatModel m = model::default_boat_model();
  m.battery.capacity = 1.0;  // 20 m of travel at K = 0.05
  world::ScenarioSpec s = open_scenario(1, Fidelity::kPlanar);
  Simulation sim(s, default_models(s, m));
  sim.follow_path(0, {{500, 0}});
  bool empty_event = false;
  for (Tick i = 0; i < static_cast<Tick>(60.0 / sim.dt_s()); ++i) {
    sim.step();
    for (const SimEvent& e : sim.last_events())
      empty_event |= e.kind == SimEventKind::kBatteryEmpty;
  }
  EXPECT_TRUE(empty_event);
  EXPECT_TRUE(sim.battery(0).empty());
  EXPECT_DOUBLE_EQ(sim.actuators(0).thrust_n[0], 0.0);
  EXPECT_LT(sim.kinematics(0).ground_speed_mps(), 0.05);
  EXPECT_LT(sim.stats(0).distance_m, 40.0);
}

TEST(ScriptedCommands, StartAtTheirTime) {
  world::ScenarioSpec s = open_scenario(2, Fidelity::kPlanar);
  world::CommandSpec c;
  c.time_s = 5.0;
  c.boat = "boat1";
  c.kind = world::CommandKind::kGoto;
  c.points_m = {{30.0, 10.0}};
  s.commands.push_back(c);
  Simulation sim(s, default_models(s));
  Tick started = -1;
  while (started < 0 && sim.tick() < 400) {
    sim.step();
    for (const SimEvent& e : sim.last_events()) {
      if (e.kind == SimEventKind::kCommand) {
        started = e.tick;
        EXPECT_EQ(e.boat, 1);
      }
    }
  }
  EXPECT_EQ(started, 200);  // 5 s at 40 Hz
  EXPECT_EQ(sim.controller(0).mode(), ControlMode::kIdle);
  EXPECT_EQ(sim.controller(1).mode(), ControlMode::kGoto);
}

}  // namespace
}  // namespace flotilla::sim

// Boat-boat avoidance in the loop (physics, controllers, ORCA): two boats head-on and two crossing
// at 90 degrees pass without contact with avoidance on, and collide with it off (so the tests can
// fail); a boat holding station on a track is passed outside the avoidance circles, on the side
// with room where a shore is near, and boats holding on a goto's point are arrived beside; both
// fidelities.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/sim/simulation.h"
#include "tests/sim/sim_fixtures.h"

namespace flotilla::sim {
namespace {

using testing::default_models;
using testing::open_scenario;
using world::Fidelity;

struct Encounter {
  int boat_contacts = 0;
  double closest_m = 1e9;  // smallest centre distance
  bool both_completed = false;
};

// Runs two boats along straight paths `a0 -> a1` and `b0 -> b1` (starting on their track's
// heading) until both complete or `limit_s` passes.
Encounter run_pair(Fidelity fidelity, bool avoidance, const Vec2& a0, const Vec2& a1,
                   const Vec2& b0, const Vec2& b1, double limit_s = 120.0) {
  world::ScenarioSpec s = open_scenario(2, fidelity, 400.0);
  s.sim.avoidance = avoidance;
  s.boats[0].position_m = a0;
  s.boats[0].yaw_rad = std::atan2((a1 - a0).y(), (a1 - a0).x());
  s.boats[1].position_m = b0;
  s.boats[1].yaw_rad = std::atan2((b1 - b0).y(), (b1 - b0).x());
  Simulation sim(s, default_models(s));
  sim.follow_path(0, {a1}, 1.5, 2.0);
  sim.follow_path(1, {b1}, 1.5, 2.0);
  Encounter e;
  int completed = 0;
  const auto limit = static_cast<Tick>(limit_s / sim.dt_s());
  while (completed < 2 && sim.tick() < limit) {
    sim.step();
    e.closest_m = std::min(
        e.closest_m,
        (sim.kinematics(0).position_m.head<2>() - sim.kinematics(1).position_m.head<2>()).norm());
    for (const SimEvent& ev : sim.last_events()) {
      e.boat_contacts += ev.kind == SimEventKind::kCollisionBoat;
      completed += ev.kind == SimEventKind::kPathCompleted;
    }
  }
  e.both_completed = completed == 2;
  return e;
}

// Steps `sim` until a `until` event or `limit_s`, counting contacts on the way.
struct RunOutcome {
  int boat_contacts = 0;
  int shore_contacts = 0;
  double closest_m = 1e9;  // boat 0's smallest centre distance to another boat
  bool done = false;
};

RunOutcome run_until(Simulation& sim, SimEventKind until, double limit_s = 120.0) {
  RunOutcome o;
  const auto limit = static_cast<Tick>(limit_s / sim.dt_s());
  while (!o.done && sim.tick() < limit) {
    sim.step();
    for (int b = 1; b < sim.boat_count(); ++b) {
      o.closest_m = std::min(
          o.closest_m,
          (sim.kinematics(0).position_m.head<2>() - sim.kinematics(b).position_m.head<2>()).norm());
    }
    for (const SimEvent& ev : sim.last_events()) {
      o.boat_contacts += ev.kind == SimEventKind::kCollisionBoat;
      o.shore_contacts += ev.kind == SimEventKind::kCollisionShore;
      o.done |= ev.kind == until;
    }
  }
  return o;
}

// Alpha follows a straight path from (-40, 0) to (40, 0) past bravo, which holds station at the
// origin (3 m radius), in `s`'s water; run until alpha's path is completed (or 120 s).
RunOutcome pass_holding_boat(world::ScenarioSpec s, double* end_s) {
  s.boats[0].position_m = {-40.0, 0.0};
  s.boats[1].position_m = {0.0, 0.0};
  Simulation sim(s, default_models(s));
  sim.follow_path(0, {{40.0, 0.0}}, 1.5, 2.0);
  sim.station_keep(1, {0.0, 0.0}, 3.0);
  const RunOutcome o = run_until(sim, SimEventKind::kPathCompleted);
  *end_s = sim.time_s();
  return o;
}

class Avoidance : public ::testing::TestWithParam<Fidelity> {};

TEST_P(Avoidance, HeadOnBoatsPassWithoutContact) {
  const Vec2 w(-40.0, 0.0);
  const Vec2 e(40.0, 0.0);
  const Encounter off = run_pair(GetParam(), false, w, e, e, w);
  EXPECT_GE(off.boat_contacts, 1) << "without avoidance the boats must meet bow to bow";
  const Encounter on = run_pair(GetParam(), true, w, e, e, w);
  EXPECT_EQ(on.boat_contacts, 0);
  // The hulls' bounding circles (0.56 m each) stay apart, and both boats get where they go.
  EXPECT_GT(on.closest_m, 2.0 * 0.56);
  EXPECT_TRUE(on.both_completed);
}

TEST_P(Avoidance, CrossingBoatsPassWithoutContact) {
  // Both reach the crossing point (0, 0) at the same time.
  const Encounter off = run_pair(GetParam(), false, {-40, 0}, {40, 0}, {0, -40}, {0, 40});
  EXPECT_GE(off.boat_contacts, 1) << "without avoidance the boats must meet at the crossing";
  const Encounter on = run_pair(GetParam(), true, {-40, 0}, {40, 0}, {0, -40}, {0, 40});
  EXPECT_EQ(on.boat_contacts, 0);
  EXPECT_GT(on.closest_m, 2.0 * 0.56);
  EXPECT_TRUE(on.both_completed);
}

TEST_P(Avoidance, ABoatHoldingStationIsPassed) {
  // Bravo holds station on alpha's track: alpha (the only avoider) goes round it, on a course laid
  // beside it from afar, so that it stays outside the two avoidance circles (1.56 m each; steering
  // round at the last moment, as the velocity avoidance alone does, it came within 2.9 m).
  double end_s = 0.0;
  const RunOutcome o = pass_holding_boat(open_scenario(2, GetParam(), 400.0), &end_s);
  EXPECT_EQ(o.boat_contacts, 0);
  EXPECT_TRUE(o.done) << "still going at " << end_s << " s";
  std::printf("a boat holding station on the track: passed %.2f m from it\n", o.closest_m);
  EXPECT_GT(o.closest_m, 2.0 * (0.56 + 1.0));
}

TEST_P(Avoidance, ABoatHoldingStationBesideAShoreIsPassedOnItsOpenSide) {
  // The same with a shore 3.5 m to the right of the track: passing bravo on the right (the
  // passing rule's side) would take alpha onto it, so it passes on the left.
  world::ScenarioSpec s = open_scenario(2, GetParam(), 400.0);
  s.world.water.points = {{-200.0, -3.5}, {200.0, -3.5}, {200.0, 200.0}, {-200.0, 200.0}};
  double end_s = 0.0;
  const RunOutcome o = pass_holding_boat(s, &end_s);
  EXPECT_TRUE(o.done) << "still going at " << end_s << " s";
  EXPECT_EQ(o.boat_contacts, 0);
  EXPECT_EQ(o.shore_contacts, 0);
  EXPECT_GT(o.closest_m, 2.0 * 0.56);
}

TEST_P(Avoidance, APointCoveredByBoatsHoldingStationCountsAsReachedBesideThem) {
  // Bravo and charlie hold station either side of alpha's goto point (a dock where two boats wait
  // after their swaps): alpha cannot come within its 2 m without touching them, so it arrives
  // beside them (without the widened radius it circles the dock until the run ends).
  world::ScenarioSpec s = open_scenario(3, GetParam(), 400.0);
  s.boats[0].position_m = {-30.0, 0.0};
  s.boats[1].position_m = {0.0, 0.8};
  s.boats[2].position_m = {0.0, -0.8};
  Simulation sim(s, default_models(s));
  sim.go_to(0, {0.0, 0.0}, 1.5, 2.0);
  sim.station_keep(1, {0.0, 0.8}, 3.0);
  sim.station_keep(2, {0.0, -0.8}, 3.0);
  const RunOutcome o = run_until(sim, SimEventKind::kGotoReached);
  const bool reached = o.done;
  std::printf("goto a point two holding boats cover: reached %s at %.1f s, %.2f m from it\n",
              reached ? "yes" : "no", sim.time_s(), sim.kinematics(0).position_m.head<2>().norm());
  EXPECT_TRUE(reached) << "still going at " << sim.time_s() << " s";
  EXPECT_EQ(o.boat_contacts, 0);
  // Arrived beside them: within the 2 m radius plus the two avoidance circles of the point.
  EXPECT_LT(sim.kinematics(0).position_m.head<2>().norm(), 2.0 + 2.0 * (0.56 + 1.0) + 0.5);
}

INSTANTIATE_TEST_SUITE_P(Fidelity, Avoidance, ::testing::Values(Fidelity::kFull, Fidelity::kPlanar),
                         [](const auto& param_info) {
                           return param_info.param == Fidelity::kFull ? std::string("Full")
                                                                      : std::string("Planar");
                         });

}  // namespace
}  // namespace flotilla::sim

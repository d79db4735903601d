// Backing off a shore that pins the hull (engine/sim/shore_back_off.h): the footprint's distance to
// a shore segment against hand-worked cases, the back-off command's direction (the fan's force
// pushes the stern off the shore), and three ways of being pinned in a 60 m box -- bow into a wall,
// lying along a wall with the turn towards it, at 45 degrees into it -- each with the point to go
// to behind the boat. With control.shore_back_off false every one of them slides along the wall
// into a corner and stays there (the behaviour issue 14 reports); with it the boat backs off,
// turns and reaches the point, in both fidelities and with both path followers.
#include "engine/sim/shore_back_off.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>

#include "engine/sim/simulation.h"
#include "tests/sim/sim_fixtures.h"

namespace flotilla::sim {
namespace {

using testing::default_models;
using testing::open_scenario;
using world::Fidelity;

constexpr double kTol = 1e-12;

// The default hull's footprint: 1.0 m x 0.5 m round the body origin.
HullFootprint hull() {
  return footprint_of(model::default_boat_model());
}

TEST(NearestShore, AWallAlongsideTheHull) {
  const ShoreSegment wall{{-5.0, 1.0}, {5.0, 1.0}};
  const auto p = nearest_shore(hull(), {0.0, 0.0}, 0.0, {&wall, 1}, 3.0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->distance_m, 0.75, kTol);  // 1 m less half the beam
  EXPECT_NEAR(p->away.x(), 0.0, kTol);
  EXPECT_NEAR(p->away.y(), -1.0, kTol);
  // Turned 90 degrees the hull's length faces the wall.
  const auto q = nearest_shore(hull(), {0.0, 0.0}, 0.5 * M_PI, {&wall, 1}, 3.0);
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->distance_m, 0.5, 1e-9);
}

TEST(NearestShore, ACornerOfTheHullIsNearest) {
  // Yawed 45 degrees: the corner (0.5, 0.25) of the body is at x = (0.5 - 0.25) / sqrt 2,
  // y = (0.5 + 0.25) / sqrt 2 in the world; a wall at y = 1 is 1 - 0.75 / sqrt 2 from it.
  const ShoreSegment wall{{-5.0, 1.0}, {5.0, 1.0}};
  const auto p = nearest_shore(hull(), {0.0, 0.0}, 0.25 * M_PI, {&wall, 1}, 3.0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->distance_m, 1.0 - 0.75 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(p->away.y(), -1.0, 1e-9);
}

TEST(NearestShore, TheEndOfASegmentPokingAtTheSide) {
  // A jetty end 0.25 m off the hull's left side: the segment's end, not a corner, is nearest.
  const ShoreSegment jetty{{0.1, 0.5}, {0.1, 5.0}};
  const auto p = nearest_shore(hull(), {0.0, 0.0}, 0.0, {&jetty, 1}, 3.0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->distance_m, 0.25, kTol);
  EXPECT_NEAR(p->away.x(), 0.0, kTol);
  EXPECT_NEAR(p->away.y(), -1.0, kTol);
}

TEST(NearestShore, OverlappingIsZeroWithTheNormalTowardsTheHull) {
  const ShoreSegment wall{{-5.0, 0.1}, {5.0, 0.1}};  // through the hull, above its centre
  const auto p = nearest_shore(hull(), {0.0, 0.0}, 0.0, {&wall, 1}, 3.0);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->distance_m, 0.0);
  EXPECT_NEAR(p->away.y(), -1.0, kTol);
}

TEST(NearestShore, FarShoresAndTheNearestOfSeveral) {
  const std::vector<ShoreSegment> shores = {
      {{-5.0, 4.0}, {5.0, 4.0}},    // 3.75 m: beyond the 3 m asked
      {{2.0, -5.0}, {2.0, 5.0}},    // 1.5 m
      {{-5.0, -1.0}, {5.0, -1.0}},  // 0.75 m: the nearest
  };
  EXPECT_FALSE(nearest_shore(hull(), {0.0, 0.0}, 0.0, {shores.data(), 1}, 3.0));
  const auto p = nearest_shore(hull(), {0.0, 0.0}, 0.0, shores, 3.0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->distance_m, 0.75, kTol);
  EXPECT_NEAR(p->away.y(), 1.0, kTol);
}

// The side force of a vectored fan is T sin(angle), T of the fraction's sign.
double side_force_sign(const physics::ActuatorCommand& c) {
  return std::copysign(1.0, c.fan_fraction[0]) * std::sin(c.vector_angle_rad);
}

TEST(BackOffCommand, VectoredFanPushesTheSternOffTheShore) {
  const model::Actuators a = model::default_boat_model().actuators;
  // Shore on the right (away to the left): reversed, the stern pushed left.
  const auto left = back_off_command(a, {0.0, 1.0}, 0.6);
  EXPECT_EQ(left.fan_fraction[0], -0.6);
  EXPECT_GT(side_force_sign(left), 0.0);
  EXPECT_NEAR(std::abs(left.vector_angle_rad), a.max_vector_angle_rad, kTol);
  const auto right = back_off_command(a, {0.0, -1.0}, 0.6);
  EXPECT_LT(side_force_sign(right), 0.0);
  // Shore dead ahead: straight astern. Shore astern: forward.
  const auto ahead = back_off_command(a, {-1.0, 0.0}, 0.6);
  EXPECT_EQ(ahead.fan_fraction[0], -0.6);
  EXPECT_EQ(ahead.vector_angle_rad, 0.0);
  EXPECT_EQ(back_off_command(a, {1.0, 0.0}, 0.6).fan_fraction[0], 0.6);
}

// Two fixed fans: the yaw moment -y_i T_i (T_i of fraction_i |fraction_i|) swings the stern
// off the shore: with the shore on the right the stern moves left, a clockwise (negative) moment.
model::Actuators differential() {
  model::Actuators a = model::default_boat_model().actuators;
  a.layout = model::ActuatorLayout::kDifferential;
  a.fans = {a.fans.front(), a.fans.front()};
  a.fans[0].position_m.y() = 0.2;
  a.fans[1].position_m.y() = -0.2;
  return a;
}

double yaw_moment(const model::Actuators& a, const physics::ActuatorCommand& c) {
  double m = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double f = c.fan_fraction[static_cast<std::size_t>(i)];
    m -= a.fans[static_cast<std::size_t>(i)].position_m.y() * f * std::abs(f);
  }
  return m;
}

TEST(BackOffCommand, DifferentialFansYawTheSternOffTheShore) {
  const model::Actuators a = differential();
  const auto left = back_off_command(a, {0.0, 1.0}, 0.6);
  EXPECT_LE(left.fan_fraction[0], 0.0);
  EXPECT_LE(left.fan_fraction[1], 0.0);
  EXPECT_LT(yaw_moment(a, left), 0.0);
  EXPECT_GT(yaw_moment(a, back_off_command(a, {0.0, -1.0}, 0.6)), 0.0);
}

TEST(AsternTurn, TurnsToTheSideAsked) {
  const model::Actuators v = model::default_boat_model().actuators;
  for (const double side : {1.0, -1.0}) {
    const auto c = astern_turn_command(v, side, 1.0);
    EXPECT_EQ(c.fan_fraction[0], -1.0);
    // Yaw moment x_f T sin(angle) of the stern fan (x_f < 0), T < 0.
    const double moment = v.fans.front().position_m.x() * -1.0 * std::sin(c.vector_angle_rad);
    EXPECT_EQ(std::copysign(1.0, moment), side);
    const model::Actuators d = differential();
    EXPECT_EQ(std::copysign(1.0, yaw_moment(d, astern_turn_command(d, side, 1.0))), side);
  }
}

// ---------------------------------------------------------------------------------------------
// In the loop: a 60 m box (walls at x, y = +-30), the boat pinned near the north wall, the point
// 29 m south of it.

struct Pinned {
  Vec2 position;
  double yaw_deg;
  const char* name;
};

const Pinned kCases[] = {
    {{0.0, 28.8}, 90.0, "BowIntoTheWall"},  // bow 0.7 m from the wall
    // Heading west, the wall to starboard: the left turn south swings the stern into it.
    {{0.0, 29.6}, 180.0, "AlongTheWallTurningTowardsIt"},
    {{0.0, 28.0}, 45.0, "AtFortyFiveDegrees"},
};

struct Outcome {
  bool reached = false;
  double seconds = 0.0;
  int back_offs = 0;
  double slid_m = 0.0;  // distance moved with the hull touching a shore
};

Outcome run(const Pinned& c, Fidelity f, world::PathGuidance g, bool back_off, double limit_s) {
  world::ScenarioSpec s = open_scenario(1, f, 60.0);
  s.sim.guidance = g;
  s.boats[0].position_m = c.position;
  s.boats[0].yaw_rad = c.yaw_deg * M_PI / 180.0;
  model::BoatModel m = model::default_boat_model();
  m.control.shore_back_off = back_off;
  Simulation sim(s, default_models(s, m));
  sim.follow_path(0, {{0.0, 0.0}});
  const std::vector<ShoreSegment> walls = {{{-30.0, -30.0}, {30.0, -30.0}},
                                           {{30.0, -30.0}, {30.0, 30.0}},
                                           {{30.0, 30.0}, {-30.0, 30.0}},
                                           {{-30.0, 30.0}, {-30.0, -30.0}}};
  Outcome o;
  Vec2 last = c.position;
  const auto limit = static_cast<Tick>(limit_s / sim.dt_s());
  while (!o.reached && sim.tick() < limit) {
    sim.step();
    for (const SimEvent& e : sim.last_events()) {
      o.reached |= e.kind == SimEventKind::kPathCompleted;
      o.back_offs += e.kind == SimEventKind::kShoreBackOff;
    }
    const physics::BoatKinematics k = sim.kinematics(0);
    const Vec2 p = k.position_m.head<2>();
    const auto near = nearest_shore(footprint_of(m), p, k.yaw_rad, walls, 3.0);
    if (near && near->distance_m <= ShoreBackOff::kContact_m) o.slid_m += (p - last).norm();
    last = p;
  }
  o.seconds = sim.time_s();
  return o;
}

using Param = std::tuple<int, Fidelity, world::PathGuidance>;

class PinnedAgainstAShore : public ::testing::TestWithParam<Param> {};

TEST_P(PinnedAgainstAShore, BacksOffAndReachesThePoint) {
  const auto [index, fidelity, guidance] = GetParam();
  const Pinned& c = kCases[index];
  const Outcome o = run(c, fidelity, guidance, true, 120.0);
  std::printf("  %s: reached %d in %.1f s, %d back-off(s), %.1f m moved touching the shore\n",
              ::testing::UnitTest::GetInstance()->current_test_info()->name(), o.reached ? 1 : 0,
              o.seconds, o.back_offs, o.slid_m);
  EXPECT_TRUE(o.reached) << "the point was not reached in 120 s";
  EXPECT_GE(o.back_offs, 1);
  // Touching for the 2 s before it counts as pinned, at under 1 m/s, and the back-off's start.
  EXPECT_LE(o.slid_m, 4.0);
}

TEST_P(PinnedAgainstAShore, WithoutTheBackOffItSlidesIntoACorner) {
  const auto [index, fidelity, guidance] = GetParam();
  const Outcome o = run(kCases[index], fidelity, guidance, false, 120.0);
  EXPECT_FALSE(o.reached);
  EXPECT_EQ(o.back_offs, 0);
  EXPECT_GE(o.slid_m, 25.0);  // along the wall to the corner, 30 m away
}

INSTANTIATE_TEST_SUITE_P(Cases, PinnedAgainstAShore,
                         ::testing::Combine(::testing::Range(0, 3),
                                            ::testing::Values(Fidelity::kFull, Fidelity::kPlanar),
                                            ::testing::Values(world::PathGuidance::kVelocityVector,
                                                              world::PathGuidance::kPivotTurns)),
                         [](const ::testing::TestParamInfo<Param>& param_info) {
                           // (No structured binding: its commas would split the macro's arguments.)
                           const Param& p = param_info.param;
                           return std::string(kCases[std::get<0>(p)].name) +
                                  (std::get<1>(p) == Fidelity::kFull ? "Full" : "Planar") +
                                  (std::get<2>(p) == world::PathGuidance::kPivotTurns
                                       ? "PivotTurns"
                                       : "VelocityVector");
                         });

}  // namespace
}  // namespace flotilla::sim

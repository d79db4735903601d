// Physics in the loop against analytic results: terminal speed, drift with the current,
// equilibrium draft and righting, planar/full agreement, shores and boat-boat contacts, divergence.
#include "engine/physics/water_world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/physics/buoyancy.h"
#include "tests/physics/physics_fixtures.h"

namespace flotilla::physics {
namespace {

using testing::dt_for;
using testing::open_water;
using testing::Rig;
using world::Fidelity;

class BothFidelities : public ::testing::TestWithParam<Fidelity> {};

// Root of X_u u + X_u|u| u^2 = T.
double terminal_speed(const model::Hydrodynamics& h, double thrust_n) {
  return (-h.x_u + std::sqrt(h.x_u * h.x_u + 4.0 * h.x_uu * thrust_n)) / (2.0 * h.x_uu);
}

// Test 1: constant thrust in still water reaches the terminal surge speed of the damping law.
TEST_P(BothFidelities, TerminalSurgeSpeedMatchesDampingLaw) {
  model::BoatModel m = model::default_boat_model();
  m.wind = {0.0, 0.0, 0.0};  // the analytic law has hydrodynamic damping only
  // No shaft reaction torque: its roll, with the high thrust line, slowly yaws a free boat
  // (tested on its own below); the law is about surge.
  m.actuators.fans[0].spin_direction = 0;
  Rig rig(open_water(), GetParam(), dt_for(GetParam()));
  const int b = rig.add(m, {});
  ActuatorCommand cmd;
  cmd.fan_fraction[0] = 0.8;
  rig.world->set_command(b, cmd);
  rig.run(60.0);
  const BoatKinematics k = rig.world->kinematics(b);
  const double thrust = rig.world->actuator_state(b).thrust_n[0];
  const double expected = terminal_speed(m.hydro, thrust);
  EXPECT_GT(expected, 1.0);
  EXPECT_NEAR(k.velocity_body_mps.x(), expected, 0.01 * expected) << "thrust " << thrust << " N";
  EXPECT_NEAR(k.velocity_world_mps.y(), 0.0, 1e-3);
}

// Test 2: an unpowered boat in a uniform current drifts with it.
TEST_P(BothFidelities, UnpoweredBoatDriftsAtCurrentSpeed) {
  world::CurrentSpec c;
  const Vec2 current(0.2 / std::sqrt(2.0), 0.2 / std::sqrt(2.0));  // 0.2 m/s at 45 deg to the hull
  c.field = world::UniformCurrent{current};
  Rig rig(open_water(), GetParam(), dt_for(GetParam()), c);
  const int b = rig.add(model::default_boat_model(), {});
  rig.run(150.0);
  const Vec2 v = rig.world->kinematics(b).velocity_world_mps.head<2>();
  EXPECT_NEAR(v.norm(), 0.2, 0.02 * 0.2);
  EXPECT_NEAR((v - current).norm(), 0.0, 0.02 * 0.2);
}

INSTANTIATE_TEST_SUITE_P(Fidelity, BothFidelities,
                         ::testing::Values(Fidelity::kFull, Fidelity::kPlanar),
                         [](const auto& param_info) {
                           return param_info.param == Fidelity::kFull ? std::string("Full")
                                                                      : std::string("Planar");
                         });

// Test 3a: full fidelity settles at the equilibrium draft m / (rho A_w).
TEST(FullFidelity, EquilibriumDraft) {
  const model::BoatModel m = model::default_boat_model();
  Rig rig(open_water(), Fidelity::kFull, 1.0 / 240.0);
  BoatPlacement p;
  p.z_m = 0.2;  // dropped from above the water
  const int b = rig.add(m, p);
  rig.run(10.0);
  const BoatKinematics k = rig.world->kinematics(b);
  const double draft = -(k.position_m.z() + m.hull.bottom_z_m);
  const double expected =
      m.mass_kg / (m.hydro.water_density_kgpm3 * m.hull.length_m * m.hull.beam_m);
  EXPECT_NEAR(draft, expected, 0.05 * expected);
  EXPECT_NEAR(k.velocity_world_mps.z(), 0.0, 1e-3);
}

// Test 3b: a tilted boat rights itself.
TEST(FullFidelity, TiltedBoatRightsItself) {
  Rig rig(open_water(), Fidelity::kFull, 1.0 / 240.0);
  BoatPlacement p;
  p.roll_rad = 0.35;
  p.pitch_rad = -0.12;
  const int b = rig.add(model::default_boat_model(), p);
  double max_roll = 0.0;
  rig.run(0.5, [&] { max_roll = std::max(max_roll, std::abs(rig.world->kinematics(b).roll_rad)); });
  rig.run(9.5);
  const BoatKinematics k = rig.world->kinematics(b);
  EXPECT_LT(std::abs(k.roll_rad), 0.01);
  EXPECT_LT(std::abs(k.pitch_rad), 0.01);
  EXPECT_LE(max_roll, 0.36);  // damped: never rolls further than it started
}

// Test 4: planar and full fidelity agree on a straight run's distance.
TEST(Fidelities, AgreeOnStraightRunDistance) {
  double distance[2];
  int i = 0;
  for (Fidelity f : {Fidelity::kFull, Fidelity::kPlanar}) {
    Rig rig(open_water(), f, dt_for(f));
    const int b = rig.add(model::default_boat_model(), {});
    ActuatorCommand cmd;
    cmd.fan_fraction[0] = 0.7;
    rig.world->set_command(b, cmd);
    rig.run(60.0);
    distance[i++] = rig.world->kinematics(b).position_m.head<2>().norm();
  }
  EXPECT_GT(distance[0], 50.0);
  EXPECT_NEAR(distance[1], distance[0], 0.02 * distance[0]);
}

// Test 9a: a boat driven at an island stops at its shore (no tunnelling), in both fidelities.
TEST_P(BothFidelities, BoatStopsAtIslandShore) {
  world::WorldSpec w = open_water(400.0);
  world::Obstacle island;
  island.name = "rock";
  island.polygon.points = {{20, -10}, {30, -10}, {32, 0}, {30, 10}, {20, 10}, {25, 0}};  // concave
  w.islands.push_back(island);
  Rig rig(w, GetParam(), dt_for(GetParam()));
  const int b = rig.add(model::default_boat_model(), {});
  ActuatorCommand cmd;
  cmd.fan_fraction[0] = 1.0;
  rig.world->set_command(b, cmd);
  bool touched = false;
  double max_x = -1e9;
  rig.run(40.0, [&] {
    max_x = std::max(max_x, rig.world->kinematics(b).position_m.x());
    for (const auto& c : rig.world->contacts_begun()) touched |= (c.boat == b && c.other < 0);
  });
  EXPECT_TRUE(touched);
  // The island's nearest point on the centre line is x = 25 (the notch); the bow is 0.5 m ahead.
  EXPECT_LT(max_x, 25.0);
  EXPECT_GT(max_x, 23.5);
  EXPECT_LT(rig.world->kinematics(b).ground_speed_mps(), 0.5);
}

// Test 9b: two boats collide head-on and separate.
TEST_P(BothFidelities, TwoBoatsCollideAndSeparate) {
  Rig rig(open_water(), GetParam(), dt_for(GetParam()));
  BoatPlacement pa, pb;
  pa.position_m = {-5.0, 0.0};
  pa.velocity_body_mps = {1.5, 0.0, 0.0};
  pb.position_m = {5.0, 0.0};
  pb.yaw_rad = M_PI;
  pb.velocity_body_mps = {1.5, 0.0, 0.0};
  const int a = rig.add(model::default_boat_model(), pa, "a");
  const int b = rig.add(model::default_boat_model(), pb, "b");
  ActuatorCommand ahead;
  ahead.fan_fraction[0] = 0.6;
  rig.world->set_command(a, ahead);
  rig.world->set_command(b, ahead);
  int collisions = 0;
  double min_gap = 1e9;
  double gap_at_contact = -1.0;
  rig.run(10.0, [&] {
    for (const auto& c : rig.world->contacts_begun()) {
      if (c.other < 0) continue;
      ++collisions;
      if (gap_at_contact < 0.0) {
        // Motors off at the first touch: restitution pushes them apart.
        rig.world->set_command(a, {});
        rig.world->set_command(b, {});
        gap_at_contact =
            rig.world->kinematics(b).position_m.x() - rig.world->kinematics(a).position_m.x();
      }
    }
    min_gap = std::min(min_gap,
                       (rig.world->kinematics(a).position_m - rig.world->kinematics(b).position_m)
                           .head<2>()
                           .norm());
  });
  EXPECT_GE(collisions, 1);
  EXPECT_GT(min_gap, 0.9);  // hulls are 1 m long: they touched, never passed through
  const double ax = rig.world->kinematics(a).position_m.x();
  const double bx = rig.world->kinematics(b).position_m.x();
  EXPECT_LT(ax, bx);                                                // each stayed on its own side
  EXPECT_GT(bx - ax, gap_at_contact + 0.2);                         // and they separated
  EXPECT_LT(rig.world->kinematics(a).velocity_world_mps.x(), 0.0);  // a moves back
}

TEST(FullFidelity, ShaftReactionTorqueRollsTheBoat) {
  Rig rig(open_water(), Fidelity::kFull, 1.0 / 240.0);
  model::BoatModel m = model::default_boat_model();
  const int b = rig.add(m, {});
  ActuatorCommand cmd;
  cmd.fan_fraction[0] = 1.0;
  rig.world->set_command(b, cmd);
  rig.run(3.0);
  // Q = P/(2 pi n) about +x (spin_direction +1) is balanced by the hydrostatic roll stiffness.
  const double n = rig.world->actuator_state(b).fan_speed_rps[0];
  const double q = rig.world->actuator_state(b).shaft_power_w / (2.0 * M_PI * n);
  const double roll = rig.world->kinematics(b).roll_rad;
  EXPECT_GT(roll, 0.0);
  const double stiffness = 1000.0 * 9.81 * m.hull.length_m * std::pow(m.hull.beam_m, 3) / 12.0;
  EXPECT_NEAR(roll, q / stiffness, 0.3 * q / stiffness);  // within the columns' discretisation
}

TEST(Divergence, ExplodingStateIsReportedWithBoatAndTime) {
  model::BoatModel m = model::default_boat_model();
  m.hydro.z_w = -1e6;  // negative heave damping: unstable by construction
  Rig rig(open_water(), Fidelity::kFull, 1.0 / 240.0);
  BoatPlacement p;
  p.z_m = 0.1;
  rig.add(m, p, "wobbly");
  try {
    rig.run(5.0);
    FAIL() << "expected PhysicsError";
  } catch (const PhysicsError& e) {
    EXPECT_EQ(e.boat(), "wobbly");
    EXPECT_LT(e.time_s(), 1.0);
    EXPECT_NE(std::string(e.what()).find("physics diverged: boat 'wobbly' at t="),
              std::string::npos)
        << e.what();
  }
}

TEST(Determinism, FreshWorldsGiveBitIdenticalStates) {
  auto run = [] {
    world::CurrentSpec c;
    c.field = world::VortexCurrent{{0, 0}, 20.0, 0.3};
    world::WindSpec w;
    w.mean_velocity_mps = {2.0, 1.0};
    w.gust_stddev_mps = 1.0;
    Rig rig(open_water(), Fidelity::kFull, 1.0 / 240.0, c, w);
    for (int i = 0; i < 4; ++i) {
      BoatPlacement p;
      p.position_m = {3.0 * i, 1.0 * i};
      p.yaw_rad = 0.4 * i;
      const int b = rig.add(model::default_boat_model(), p);
      ActuatorCommand cmd;
      cmd.fan_fraction[0] = 0.5 + 0.1 * i;
      cmd.vector_angle_rad = 0.1 * i;
      rig.world->set_command(b, cmd);
    }
    rig.run(20.0);
    std::vector<double> s;
    rig.world->append_state(s);
    return s;
  };
  const auto a = run();
  const auto b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "index " << i;
}

}  // namespace
}  // namespace flotilla::physics

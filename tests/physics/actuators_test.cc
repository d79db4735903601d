// Fan thrust, power, motor lag and servo limits.
#include "engine/physics/actuators.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flotilla::physics {
namespace {

model::Actuators vectored() {
  return model::default_boat_model().actuators;
}

TEST(Fan, ThrustAndPowerAtMaxSpeed) {
  const model::Fan fan = vectored().fans[0];
  // C_T rho n^2 D^4 = 0.1 * 1.225 * 150^2 * 0.3^4 = 22.3 N; shaft power 0.05*1.225*150^3*0.3^5.
  EXPECT_NEAR(fan_thrust_n(fan, 150.0, 0.0), 22.326, 1e-3);
  EXPECT_NEAR(fan_shaft_power_w(fan, 150.0), 502.3, 0.1);
  EXPECT_NEAR(fan_thrust_n(fan, -150.0, 0.0), -22.326, 1e-3);
  EXPECT_NEAR(fan_speed_for_thrust(fan, fan_thrust_n(fan, 100.0, 0.0)), 100.0, 1e-9);
}

TEST(Fan, ThrustRollsOffWithInflow) {
  const model::Fan fan = vectored().fans[0];
  const double n = 100.0;
  const double j = 0.35;  // half of J0
  EXPECT_NEAR(fan_thrust_n(fan, n, j * n * fan.diameter_m), 0.5 * fan_thrust_n(fan, n, 0.0), 1e-9);
  EXPECT_DOUBLE_EQ(fan_thrust_n(fan, n, 0.8 * n * fan.diameter_m), 0.0);  // beyond J0
}

TEST(Motor, FirstOrderLag) {
  const model::Actuators a = vectored();
  ActuatorState s;
  ActuatorCommand c;
  c.fan_fraction[0] = 1.0;
  const double dt = 0.001;
  for (int i = 0; i < 150; ++i) advance_actuators(a, c, true, dt, s);  // one time constant
  EXPECT_NEAR(s.fan_speed_rps[0], 150.0 * (1.0 - std::exp(-1.0)), 1e-6);
  advance_actuators(a, c, false, 10.0, s);  // unpowered: spins down
  EXPECT_NEAR(s.fan_speed_rps[0], 0.0, 1e-9);
}

TEST(Servo, RateAndAngleLimits) {
  const model::Actuators a = vectored();
  ActuatorState s;
  ActuatorCommand c;
  c.vector_angle_rad = 1.5;  // beyond the 40 deg limit
  advance_actuators(a, c, true, 0.1, s);
  EXPECT_NEAR(s.vector_angle_rad, 0.2, 1e-12);  // 2 rad/s * 0.1 s
  for (int i = 0; i < 100; ++i) advance_actuators(a, c, true, 0.1, s);
  EXPECT_NEAR(s.vector_angle_rad, a.max_vector_angle_rad, 1e-12);
}

TEST(Wrench, VectoredThrustTurnsTheBoat) {
  model::Actuators a = vectored();
  ActuatorState s;
  s.fan_speed_rps[0] = 100.0;
  s.vector_angle_rad = -0.3;  // stern fan pushes to the right -> bow turns left (positive yaw)
  const Wrench w = actuator_wrench(a, Eigen::Vector3d::Zero(), 0.0, s);
  const double t = fan_thrust_n(a.fans[0], 100.0, 0.0);
  EXPECT_NEAR(w.force.x(), t * std::cos(-0.3), 1e-9);
  EXPECT_NEAR(w.force.y(), t * std::sin(-0.3), 1e-9);
  EXPECT_GT(w.torque.z(), 0.0);
  EXPECT_NEAR(w.torque.z(), a.fans[0].position_m.x() * t * std::sin(-0.3), 1e-9);
  EXPECT_NEAR(s.thrust_n[0], t, 1e-12);
  EXPECT_NEAR(s.electrical_power_w, fan_shaft_power_w(a.fans[0], 100.0) / 0.6, 1e-9);
}

TEST(Wrench, DifferentialThrustGivesYawMoment) {
  model::Actuators a;
  a.layout = model::ActuatorLayout::kDifferential;
  model::Fan left, right;
  left.position_m = {-0.4, 0.2, 0.2};
  right.position_m = {-0.4, -0.2, 0.2};
  a.fans = {left, right};
  ActuatorState s;
  s.fan_speed_rps = {60.0, 100.0};  // right fan stronger -> turn left
  const Wrench w = actuator_wrench(a, Eigen::Vector3d::Zero(), 0.0, s);
  const double tl = fan_thrust_n(left, 60.0, 0.0), tr = fan_thrust_n(right, 100.0, 0.0);
  EXPECT_NEAR(w.force.x(), tl + tr, 1e-9);
  EXPECT_NEAR(w.torque.z(), 0.2 * (tr - tl), 1e-9);
}

}  // namespace
}  // namespace flotilla::physics

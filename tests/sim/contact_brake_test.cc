// The controller's last reflex under the avoidance (BoatController::brake_before_contact): a boat
// whose present ground velocity meets another boat within 2 s, or that lies within the two
// avoidance circles (and 1 m) of a boat that does not avoid without getting away from it, reverses
// or pushes its fan along the bow, away from it; nothing changes when the contact is further off,
// when the bow points across, or with control.contact_brake false. One control step of the
// controller, no physics.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/model/boat_model.h"
#include "engine/sim/boat_controller.h"

namespace flotilla::sim {
namespace {

constexpr double kHullRadius_m = 0.56;  // the default collision box's bounding circle
constexpr double kAvoidRadius_m = kHullRadius_m + 1.0;

AvoidanceBody body(const Vec2& p, const Vec2& v) {
  AvoidanceBody b;
  b.position_m = p;
  b.velocity_mps = v;
  b.hull_radius_m = kHullRadius_m;
  b.radius_m = kAvoidRadius_m;
  return b;
}

// One control step of a boat at the origin with bow `yaw_rad` and ground velocity `v`, following a
// path to (40, 0), beside a boat at `other_p` moving at `other_v` (that does not avoid, unless
// `other_avoids`).
physics::ActuatorCommand step(double yaw_rad, const Vec2& v, const Vec2& other_p,
                              const Vec2& other_v, bool brake = true, bool other_avoids = false) {
  model::BoatModel m = model::default_boat_model();
  m.control.contact_brake = brake;
  BoatController c(m);
  c.follow_path({{40.0, 0.0}}, 1.5, 2.0);
  AvoidanceInput in;
  in.self = body({0.0, 0.0}, v);
  in.neighbours.push_back({body(other_p, other_v), other_avoids});
  c.set_avoidance(in);
  physics::BoatKinematics k;
  k.yaw_rad = yaw_rad;
  k.orientation = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ());
  k.velocity_world_mps = Eigen::Vector3d(v.x(), v.y(), 0.0);
  k.velocity_body_mps = k.orientation.inverse() * k.velocity_world_mps;
  std::vector<ControlEvent> events;
  return c.update(k, 0.05, events);
}

TEST(ContactBrake, ReversesTheFanWhenItsWayCarriesItOntoABoatAhead) {
  // 2.5 m apart centre to centre, closing at 1.2 m/s: the hulls' circles (0.81 m each) touch in
  // 0.7 s.
  const physics::ActuatorCommand cmd = step(0.0, {1.2, 0.0}, {2.5, 0.0}, {0.0, 0.0});
  EXPECT_LT(cmd.fan_fraction[0], 0.0);
  EXPECT_DOUBLE_EQ(cmd.vector_angle_rad, 0.0);
}

TEST(ContactBrake, PushesAheadWhenItSlidesSternFirstOntoABoat) {
  const physics::ActuatorCommand cmd = step(0.0, {-0.8, 0.0}, {-2.0, 0.0}, {0.0, 0.0});
  EXPECT_GT(cmd.fan_fraction[0], 0.0);
  EXPECT_DOUBLE_EQ(cmd.vector_angle_rad, 0.0);
}

TEST(ContactBrake, BacksAwayFromABoatThatClosesOnIt) {
  // It is the other boat that moves (it does not avoid): the fan takes this one out of its way.
  const physics::ActuatorCommand cmd = step(0.0, {0.0, 0.0}, {2.5, 0.0}, {-1.2, 0.0});
  EXPECT_LT(cmd.fan_fraction[0], 0.0);
}

TEST(ContactBrake, StandsOffABoatThatDoesNotAvoidWhenTheCurrentCarriesBoth) {
  // 2.5 m apart, inside the two avoidance circles (3.1 m), both carried east at 0.5 m/s: they do
  // not close, but nothing parts them either. From a boat that avoids too the boat keeps its
  // command: the two avoidances part them.
  const physics::ActuatorCommand cmd = step(0.0, {0.5, 0.0}, {2.5, 0.0}, {0.5, 0.0});
  EXPECT_LT(cmd.fan_fraction[0], 0.0);
  EXPECT_DOUBLE_EQ(cmd.vector_angle_rad, 0.0);  // the brake's, not a turn on the spot astern
  const physics::ActuatorCommand with = step(0.0, {0.5, 0.0}, {2.5, 0.0}, {0.5, 0.0}, true, true);
  const physics::ActuatorCommand without =
      step(0.0, {0.5, 0.0}, {2.5, 0.0}, {0.5, 0.0}, false, true);
  EXPECT_EQ(with.fan_fraction, without.fan_fraction);
  EXPECT_EQ(with.vector_angle_rad, without.vector_angle_rad);
}

TEST(ContactBrake, LeavesTheCommandAloneOtherwise) {
  const physics::ActuatorCommand off = step(0.0, {1.2, 0.0}, {2.5, 0.0}, {0.0, 0.0}, false);
  EXPECT_GE(off.fan_fraction[0], 0.0) << "control.contact_brake false: the fan is never reversed";
  // The contact 5.3 s away at the present velocities, beyond the 2 s horizon.
  const physics::ActuatorCommand far = step(0.0, {1.2, 0.0}, {8.0, 0.0}, {0.0, 0.0});
  EXPECT_GE(far.fan_fraction[0], 0.0);
  // Opening, not closing.
  const physics::ActuatorCommand opening = step(0.0, {-1.2, 0.0}, {2.5, 0.0}, {0.0, 0.0});
  EXPECT_GE(opening.fan_fraction[0], 0.0);
  // The bow across the line to the other boat (cosine 0): the fan along it cannot brake.
  const physics::ActuatorCommand across = step(0.5 * M_PI, {1.2, 0.0}, {2.5, 0.0}, {0.0, 0.0});
  EXPECT_GE(across.fan_fraction[0], 0.0);
}

}  // namespace
}  // namespace flotilla::sim

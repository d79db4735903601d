// A boat pinned against a shore backs off instead of sliding along it. An air-boat turns by
// pushing its stern sideways with the fan, so a hull lying along a shore with the shore on the side
// it must turn to cannot turn (the stern is pressed into the shore) and, with the fan on, slides
// along the shore until it is stuck in a corner; a hull with its bow in the shore is pressed into
// it the same way. What a pilot does: reverse the fan with the servo set so that the stern swings
// away from the shore (the way a car backs out of a parking space), until there is room to turn.
//
// ShoreBackOff watches the hull's distance to the shore segments at the control rate. The hull
// touching a shore (within kContact_m) for kPinned_s without getting away from it is pinned; it
// then backs off until it is kClear_m from every shore (or for at most kMaxBackOff_s), and the path
// follower takes over again. The hull is the collision box's footprint on the water plane.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "engine/core/geometry.h"
#include "engine/model/boat_model.h"
#include "engine/physics/actuators.h"
#include "engine/physics/water_world.h"
#include "engine/sim/collision_avoidance.h"

namespace flotilla::sim {

// The hull's footprint on the water plane: a rectangle in the body frame.
struct HullFootprint {
  Vec2 center_m{0.0, 0.0};        // the collision box's centre, body frame
  Vec2 half_extent_m{0.5, 0.25};  // half its length and half its beam
};

HullFootprint footprint_of(const model::BoatModel& m);

// The shore nearest to a hull.
struct ShoreProximity {
  double distance_m = 0.0;  // 0 when the footprint overlaps the shore line
  Vec2 away{1.0, 0.0};      // unit vector from the shore's nearest point towards the hull
};

// The nearest of `shores` to the footprint at `position` (the body origin) and `yaw_rad`, if one is
// within `within_m` of it; exact for a rectangle and a segment (the smallest of the corners'
// distances to the segment and the segment's ends' distances to the rectangle, or 0 where the two
// cross). Ties keep the first segment in the given order.
std::optional<ShoreProximity> nearest_shore(const HullFootprint& hull, const Vec2& position,
                                            double yaw_rad, std::span<const ShoreSegment> shores,
                                            double within_m);

class ShoreBackOff {
 public:
  static constexpr double kContact_m = 0.2;  // the hull this close to a shore touches it
  static constexpr double kPinned_s = 2.0;   // touching this long, not getting away: pinned
  static constexpr double kAway_mps = 0.15;  // ... getting away: moving off it at least this fast
  static constexpr double kClear_m = 3.0;    // back off until the hull is this far off
  static constexpr double kMaxBackOff_s = 10.0;  // ... or for this long at most
  static constexpr double kFanFraction = 0.6;    // the fan fraction while backing off

  // The command while backing off, or nothing: the path follower steers. `dt_s` is the control
  // period. Without shores (none given, or none near) it never backs off.
  std::optional<physics::ActuatorCommand> update(const physics::BoatKinematics& k,
                                                 const HullFootprint& hull,
                                                 std::span<const ShoreSegment> shores,
                                                 const model::Actuators& actuators, double dt_s);
  bool backing_off() const { return backing_s_ >= 0.0; }
  // Forgets a contact and stops a back-off (a new command, a stop).
  void reset();
  // Its state for determinism hashes: nothing while it has seen no contact (so runs that never
  // touch a shore hash as before it existed).
  void append_state(std::vector<double>& out) const;

 private:
  double pinned_s_ = 0.0;    // how long the hull has touched a shore without getting away
  double backing_s_ = -1.0;  // how long it has been backing off; negative: it is not
};

// The back-off command: the fan reversed at `fraction` with the servo set so that the stern
// swings along `away_body` (the shore's away direction in the body frame; a shore behind the hull
// gives the fan forward instead); for two fans, the reverse thrust split to yaw the same way.
physics::ActuatorCommand back_off_command(const model::Actuators& actuators, const Vec2& away_body,
                                          double fraction);

// A turn on the spot to `side` (+1 left, -1 right) with the fan reversed at `fraction`: the servo
// hard over the other way from a forward turn's (for two fans, the inner fan reversed). It backs
// the hull away while it turns, for a bow that faces a shore.
physics::ActuatorCommand astern_turn_command(const model::Actuators& actuators, double side,
                                             double fraction);

}  // namespace flotilla::sim

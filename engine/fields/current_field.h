// The water current at a point and time: the one query function used by the physics (relative
// velocity of every hull) and by the renderer (tint and flow arrows). Built from
// world::CurrentSpec.
#pragma once

#include "engine/core/geometry.h"
#include "engine/world/world_spec.h"

namespace flotilla::fields {

class CurrentField {
 public:
  CurrentField() = default;
  explicit CurrentField(world::CurrentSpec spec);

  // Velocity of the water (m/s, ENU) at position p_m (m) and simulated time t_s (s).
  Vec2 velocity(const Vec2& p_m, double t_s) const;
  // Largest speed of the steady field (before time variation), for colour scales.
  double nominal_max_speed_mps() const;

  const world::CurrentSpec& spec() const { return spec_; }

 private:
  Vec2 steady(const Vec2& p_m) const;
  world::CurrentSpec spec_;
};

}  // namespace flotilla::fields

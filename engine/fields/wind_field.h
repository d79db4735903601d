// Wind over the water: a mean velocity plus seeded first-order Gauss-Markov gusts per axis,
// uniform in space. Advanced once per physics tick from its own RNG stream.
#pragma once

#include "engine/core/geometry.h"
#include "engine/core/rng.h"
#include "engine/world/world_spec.h"

namespace flotilla::fields {

class WindField {
 public:
  WindField() = default;
  WindField(world::WindSpec spec, RngStream rng);

  // Advances the gust process by dt_s.
  void advance(double dt_s);
  // Velocity of the air (m/s, ENU) now.
  Vec2 velocity() const { return spec_.mean_velocity_mps + gust_; }

  const world::WindSpec& spec() const { return spec_; }
  const Vec2& gust() const { return gust_; }
  const RngStream& rng() const { return rng_; }

 private:
  world::WindSpec spec_;
  RngStream rng_;
  Vec2 gust_{0.0, 0.0};
  double cached_dt_s_ = -1.0;
  double decay_ = 0.0;
  double drive_ = 0.0;
};

}  // namespace flotilla::fields

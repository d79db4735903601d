// Gauss-Markov gusts: g <- a g + sigma sqrt(1 - a^2) N(0,1), a = exp(-dt/T); stationary std =
// sigma.
#include "engine/fields/wind_field.h"

#include <cmath>

namespace flotilla::fields {

WindField::WindField(world::WindSpec spec, RngStream rng) : spec_(std::move(spec)), rng_(rng) {}

void WindField::advance(double dt_s) {
  if (spec_.gust_stddev_mps <= 0.0 || spec_.gust_time_constant_s <= 0.0) return;
  if (dt_s != cached_dt_s_) {
    cached_dt_s_ = dt_s;
    decay_ = std::exp(-dt_s / spec_.gust_time_constant_s);
    drive_ = spec_.gust_stddev_mps * std::sqrt(1.0 - decay_ * decay_);
  }
  const double gx = rng_.normal();
  const double gy = rng_.normal();
  gust_ = decay_ * gust_ + drive_ * Vec2(gx, gy);
}

}  // namespace flotilla::fields

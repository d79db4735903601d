// Current field models: uniform, river channel (parabolic), Rankine vortex, bilinear grid.
#include "engine/fields/current_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flotilla::fields {
namespace {

Vec2 river(const world::RiverCurrent& c, const Vec2& p) {
  const Vec2 axis = c.to_m - c.from_m;
  const double len = axis.norm();
  if (len <= 0.0 || c.half_width_m <= 0.0) return Vec2::Zero();
  const Vec2 dir = axis / len;
  const Vec2 rel = p - c.from_m;
  const double lateral = dir.x() * rel.y() - dir.y() * rel.x();  // signed distance from centre line
  const double s = lateral / c.half_width_m;
  if (std::abs(s) >= 1.0) return Vec2::Zero();
  return dir * (c.max_speed_mps * (1.0 - s * s));
}

Vec2 vortex(const world::VortexCurrent& c, const Vec2& p) {
  const Vec2 rel = p - c.centre_m;
  const double r = rel.norm();
  if (r <= 0.0 || c.core_radius_m <= 0.0) return Vec2::Zero();
  const double speed = r <= c.core_radius_m ? c.max_speed_mps * r / c.core_radius_m
                                            : c.max_speed_mps * c.core_radius_m / r;
  const Vec2 tangent(-rel.y() / r, rel.x() / r);  // counter-clockwise
  return tangent * speed;
}

Vec2 grid(const world::GridCurrent& g, const Vec2& p) {
  if (g.nx <= 0 || g.ny <= 0 || g.samples.empty() || g.spacing_m <= 0.0) return Vec2::Zero();
  const double fx = std::clamp((p.x() - g.origin_m.x()) / g.spacing_m, 0.0, double(g.nx - 1));
  const double fy = std::clamp((p.y() - g.origin_m.y()) / g.spacing_m, 0.0, double(g.ny - 1));
  const int ix = std::min(static_cast<int>(fx), std::max(g.nx - 2, 0));
  const int iy = std::min(static_cast<int>(fy), std::max(g.ny - 2, 0));
  const int ix1 = std::min(ix + 1, g.nx - 1);
  const int iy1 = std::min(iy + 1, g.ny - 1);
  const double tx = fx - ix, ty = fy - iy;
  auto at = [&](int x, int y) { return g.samples[static_cast<std::size_t>(y * g.nx + x)]; };
  return (1 - tx) * (1 - ty) * at(ix, iy) + tx * (1 - ty) * at(ix1, iy) +
         (1 - tx) * ty * at(ix, iy1) + tx * ty * at(ix1, iy1);
}

}  // namespace

CurrentField::CurrentField(world::CurrentSpec spec) : spec_(std::move(spec)) {}

Vec2 CurrentField::steady(const Vec2& p) const {
  return std::visit(
      [&](const auto& f) -> Vec2 {
        using T = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<T, world::UniformCurrent>) {
          return f.velocity_mps;
        } else if constexpr (std::is_same_v<T, world::RiverCurrent>) {
          return river(f, p);
        } else if constexpr (std::is_same_v<T, world::VortexCurrent>) {
          return vortex(f, p);
        } else {
          return grid(f, p);
        }
      },
      spec_.field);
}

Vec2 CurrentField::velocity(const Vec2& p_m, double t_s) const {
  Vec2 v = steady(p_m);
  if (spec_.variation && spec_.variation->period_s > 0.0) {
    const auto& tv = *spec_.variation;
    v *= 1.0 + tv.amplitude * std::sin(2.0 * std::numbers::pi * t_s / tv.period_s + tv.phase_rad);
  }
  return v;
}

double CurrentField::nominal_max_speed_mps() const {
  return std::visit(
      [](const auto& f) -> double {
        using T = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<T, world::UniformCurrent>) {
          return f.velocity_mps.norm();
        } else if constexpr (std::is_same_v<T, world::GridCurrent>) {
          double m = 0.0;
          for (const auto& s : f.samples) m = std::max(m, s.norm());
          return m;
        } else {
          return f.max_speed_mps;
        }
      },
      spec_.field);
}

}  // namespace flotilla::fields

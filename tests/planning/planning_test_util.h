// Hand-built worlds and an independent clearance check for the planning tests.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/core/geometry.h"
#include "engine/world/world_spec.h"

namespace flotilla::planning::testing {

inline Polygon rect(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// A regular n-gon inscribed in the circle of `radius` around `centre`.
inline Polygon circle(const Vec2& centre, double radius, int n) {
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    p.points.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

inline world::WorldSpec make_world(const std::string& name, Polygon water,
                                   std::vector<Polygon> islands = {},
                                   std::vector<Polygon> obstacles = {}) {
  world::WorldSpec w;
  w.name = name;
  w.water = std::move(water);
  for (std::size_t i = 0; i < islands.size(); ++i) {
    w.islands.push_back({"island" + std::to_string(i), std::move(islands[i]), {}});
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    w.obstacles.push_back({"obstacle" + std::to_string(i), std::move(obstacles[i]), {}});
  }
  return w;
}

// Lake [-100, 100]^2 with the square island [-10, 10]^2.
inline world::WorldSpec square_island_world() {
  return make_world("square", rect(-100, -100, 100, 100), {rect(-10, -10, 10, 10)});
}

// U-shaped lake: two arms (x in [0, 30] and [70, 100], y up to 100) joined by a base (y in [0,
// 30]).
inline world::WorldSpec u_lake_world() {
  return make_world(
      "u_lake",
      Polygon{{{0, 0}, {100, 0}, {100, 100}, {70, 100}, {70, 30}, {30, 30}, {30, 100}, {0, 100}}});
}

// Independent check of a polyline: every point sampled every `step_m` is in the water, outside
// the islands and obstacles, and at least `clearance_m` (less a micrometre) from every edge.
inline bool polyline_keeps_clearance(const world::WorldSpec& w, const std::vector<Vec2>& pts,
                                     double clearance_m, std::string* why, double step_m = 0.05) {
  std::vector<const Polygon*> solids;
  for (const auto& o : w.islands) solids.push_back(&o.polygon);
  for (const auto& o : w.obstacles) solids.push_back(&o.polygon);
  for (std::size_t s = 0; s + 1 < pts.size(); ++s) {
    const Vec2 a = pts[s], b = pts[s + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m)));
    for (int k = 0; k <= n; ++k) {
      const Vec2 p = a + (b - a) * (static_cast<double>(k) / n);
      double d = distance_to_boundary(w.water, p);
      bool ok = contains(w.water, p);
      for (const Polygon* solid : solids) {
        ok = ok && !contains(*solid, p);
        d = std::min(d, distance_to_boundary(*solid, p));
      }
      if (!ok || d < clearance_m - 1e-6) {
        *why = "segment " + std::to_string(s) + " at (" + std::to_string(p.x()) + ", " +
               std::to_string(p.y()) + "): " + (ok ? "clearance " + std::to_string(d) : "on land");
        return false;
      }
    }
  }
  return true;
}

inline double polyline_length(const Vec2& from, const std::vector<Vec2>& pts) {
  double len = 0.0;
  Vec2 at = from;
  for (const Vec2& p : pts) {
    len += (p - at).norm();
    at = p;
  }
  return len;
}

}  // namespace flotilla::planning::testing

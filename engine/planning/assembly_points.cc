// Ring-pattern assembly points and a greedy-plus-swaps boat-to-point assignment.
#include "engine/planning/assembly_points.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace flotilla::planning {

std::vector<Vec2> assembly_points(const Vec2& center, int count, double spacing_m,
                                  const PathPlanner& planner) {
  if (!(std::isfinite(spacing_m) && spacing_m > 0.0)) {
    std::ostringstream msg;
    msg << "assembly points: spacing_m must be a positive number of metres, got " << spacing_m;
    throw std::invalid_argument(msg.str());
  }
  std::vector<Vec2> taken;
  if (count <= 0) return taken;
  // Beyond the farthest corner of the water's bounding box a ring holds no water.
  double max_r = 0.0;
  for (const Vec2& corner : {planner.water_lo(), planner.water_hi(),
                             Vec2(planner.water_lo().x(), planner.water_hi().y()),
                             Vec2(planner.water_hi().x(), planner.water_lo().y())}) {
    max_r = std::max(max_r, (corner - center).norm());
  }
  auto consider = [&](const Vec2& q) {
    if (!planner.is_free(q)) return;
    if (!taken.empty() && !std::isfinite(planner.distance(taken.front(), q))) return;
    taken.push_back(q);
  };
  consider(center);
  for (int k = 1; static_cast<int>(taken.size()) < count && (k - 1) * spacing_m <= max_r; ++k) {
    // As many points as keep the chord >= spacing; the radius is a hair larger against rounding.
    const int m = static_cast<int>(std::floor(std::numbers::pi / std::asin(0.5 / k) + 1e-9));
    const double r = k * spacing_m * (1.0 + 1e-9);
    for (int j = 0; j < m && static_cast<int>(taken.size()) < count; ++j) {
      const double angle = 2.0 * std::numbers::pi * j / m;
      consider(center + r * Vec2(std::cos(angle), std::sin(angle)));
    }
  }
  if (static_cast<int>(taken.size()) < count) {
    std::ostringstream msg;
    msg << "assembly points: only " << taken.size() << " of " << count << " points at least "
        << spacing_m << " m apart fit in the free water of world '" << planner.world_name()
        << "' around (" << center.x() << ", " << center.y()
        << "); use a smaller spacing or another centre";
    throw std::invalid_argument(msg.str());
  }
  return taken;
}

namespace {

// A sum of distances where unreachable pairs count first: (number of infinite terms, finite sum).
struct Cost {
  int infinite = 0;
  double finite = 0.0;
  Cost operator+(const Cost& o) const { return {infinite + o.infinite, finite + o.finite}; }
  // Strictly better by more than rounding noise.
  bool better_than(const Cost& o) const {
    if (infinite != o.infinite) return infinite < o.infinite;
    return finite < o.finite - 1e-9 * std::max(1.0, std::abs(o.finite));
  }
};
Cost cost_of(double d) {
  return std::isfinite(d) ? Cost{0, d} : Cost{1, 0.0};
}

}  // namespace

std::vector<int> assign_points(const std::vector<Vec2>& boats, const std::vector<Vec2>& points,
                               const DistanceFn& distance) {
  const std::size_t nb = boats.size(), np = points.size();
  if (np < nb) {
    throw std::invalid_argument("assign points: " + std::to_string(nb) + " boats but only " +
                                std::to_string(np) + " points");
  }
  std::vector<double> d(nb * np);
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  pairs.reserve(nb * np);
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t p = 0; p < np; ++p) {
      double v = distance(boats[b], points[p]);
      if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
      d[b * np + p] = v;
      pairs.emplace_back(v, b, p);
    }
  }
  std::sort(pairs.begin(), pairs.end());  // by distance, then boat, then point

  std::vector<int> point_of(nb, -1);
  std::vector<int> boat_at(np, -1);
  for (const auto& [v, b, p] : pairs) {
    if (point_of[b] >= 0 || boat_at[p] >= 0) continue;
    point_of[b] = static_cast<int>(p);
    boat_at[p] = static_cast<int>(b);
  }

  auto c = [&](std::size_t b, int p) { return cost_of(d[b * np + static_cast<std::size_t>(p)]); };
  const int kMaxPasses =
      1000;  // each improvement is strict, so this only bounds pathological input
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    bool improved = false;
    for (std::size_t b = 0; b < nb; ++b) {
      for (std::size_t p = 0; p < np; ++p) {
        const int pi = static_cast<int>(p);
        if (point_of[b] == pi) continue;
        const int other = boat_at[p];  // swap with that boat, or move to a free point
        const Cost before = other < 0 ? c(b, point_of[b])
                                      : c(b, point_of[b]) + c(static_cast<std::size_t>(other), pi);
        const Cost after =
            other < 0 ? c(b, pi) : c(b, pi) + c(static_cast<std::size_t>(other), point_of[b]);
        if (!after.better_than(before)) continue;
        const int mine = point_of[b];
        boat_at[static_cast<std::size_t>(mine)] = other;
        if (other >= 0) point_of[static_cast<std::size_t>(other)] = mine;
        point_of[b] = pi;
        boat_at[p] = static_cast<int>(b);
        improved = true;
      }
    }
    if (!improved) break;
  }
  return point_of;
}

}  // namespace flotilla::planning

// Seeded random measurement locations in the free water.
#include "engine/planning/location_generator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace flotilla::planning {

std::vector<Vec2> generate_locations(const PathPlanner& planner, const LocationRequest& request,
                                     RngStream& rng) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("location generator: " + what);
  };
  if (request.count < 0) fail("count must not be negative, got " + std::to_string(request.count));
  if (!(request.min_spacing_m >= 0.0) || !std::isfinite(request.min_spacing_m)) {
    std::ostringstream msg;
    msg << "min_spacing_m must be a non-negative number of metres, got " << request.min_spacing_m;
    fail(msg.str());
  }
  if (request.max_tries_per_location <= 0) {
    fail("max_tries_per_location must be positive, got " +
         std::to_string(request.max_tries_per_location));
  }
  if (request.region && request.region->points.size() < 3) {
    fail("the region needs at least 3 points, got " +
         std::to_string(request.region->points.size()));
  }

  Vec2 lo = planner.water_lo(), hi = planner.water_hi();
  if (request.region) {
    Vec2 rlo = request.region->points.front(), rhi = rlo;
    for (const Vec2& p : request.region->points) {
      rlo = rlo.cwiseMin(p);
      rhi = rhi.cwiseMax(p);
    }
    lo = lo.cwiseMax(rlo);
    hi = hi.cwiseMin(rhi);
  }
  const bool empty_box = lo.x() > hi.x() || lo.y() > hi.y();

  std::vector<Vec2> out;
  const long long budget = static_cast<long long>(request.count) * request.max_tries_per_location;
  long long tries = 0;
  const double spacing2 = request.min_spacing_m * request.min_spacing_m;
  while (static_cast<int>(out.size()) < request.count && tries < budget && !empty_box) {
    ++tries;
    const double x = rng.uniform(lo.x(), hi.x());
    const double y = rng.uniform(lo.y(), hi.y());
    const Vec2 p(x, y);
    if (request.region && !contains(*request.region, p)) continue;
    if (!planner.is_free(p)) continue;
    bool spaced = true;
    for (const Vec2& q : out) {
      if ((p - q).squaredNorm() < spacing2) {
        spaced = false;
        break;
      }
    }
    if (!spaced) continue;
    if (request.reachable_from && !std::isfinite(planner.distance(*request.reachable_from, p))) {
      continue;
    }
    out.push_back(p);
  }
  if (static_cast<int>(out.size()) < request.count) {
    std::ostringstream msg;
    msg << "cannot place " << request.count << " locations at least " << request.min_spacing_m
        << " m apart in the free water (clearance " << planner.options().clearance_m
        << " m) of world '" << planner.world_name() << "'"
        << (request.region ? " inside the given region" : "")
        << (request.reachable_from ? " reachable from the start point" : "") << ": placed "
        << out.size() << " after " << tries
        << " tries; lower the count or the spacing, or enlarge the region";
    fail(msg.str());
  }
  return out;
}

}  // namespace flotilla::planning

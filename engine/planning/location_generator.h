// Measurement locations for scenarios: seeded random free points in the water (optionally in a
// region), spaced apart.
#pragma once

#include <optional>
#include <vector>

#include "engine/core/geometry.h"
#include "engine/core/rng.h"
#include "engine/planning/path_planner.h"

namespace flotilla::planning {

struct LocationRequest {
  int count = 0;
  double min_spacing_m = 0.0;       // between any two generated locations
  std::optional<Polygon> region{};  // when set, locations lie inside it (boundary included)
  // When set, every location must be reachable from this point (planner.distance finite).
  std::optional<Vec2> reachable_from{};
  int max_tries_per_location = 1000;  // the budget is count * this many candidate draws
};

// Draws candidates uniformly in the bounding box of the water (intersected with the region's box)
// from `rng` (two draws per candidate: x then y) and keeps a candidate when it lies in the region,
// planner.is_free holds, it is at least min_spacing_m from every kept location, and (if asked) it
// is reachable. Returns the locations in the order they were found. The same rng state gives the
// same locations.
// Throws std::invalid_argument with a message naming the world, the count, the spacing and how many
// were placed when the budget runs out, or when the request itself is invalid (negative count or
// spacing, non-positive max_tries_per_location, a region with fewer than 3 points).
std::vector<Vec2> generate_locations(const PathPlanner& planner, const LocationRequest& request,
                                     RngStream& rng);

}  // namespace flotilla::planning

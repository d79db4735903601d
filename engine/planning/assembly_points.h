// AssembleLocationRequest: a distinct safe waiting point per boat around a centre, and which boat
// goes to which point.
#pragma once

#include <vector>

#include "engine/core/geometry.h"
#include "engine/planning/allocation.h"
#include "engine/planning/path_planner.h"

namespace flotilla::planning {

// `count` distinct free points around `center`, pairwise at least `spacing_m` apart, nearest to
// the centre first. Candidates come in rings: the centre itself, then ring k (k = 1, 2, ...) of
// radius k * spacing_m with as many points as fit at spacing_m (6 on the first), starting east and
// going anticlockwise. A candidate is taken when planner.is_free holds and the planner finds a
// path to it from the first point taken (so all points lie in one body of water). Rings stop
// beyond the water's bounding box. Returns {} for count <= 0.
// Throws std::invalid_argument when spacing_m is not positive or fewer than `count` points fit.
std::vector<Vec2> assembly_points(const Vec2& center, int count, double spacing_m,
                                  const PathPlanner& planner);

// Which point each boat goes to (an index into `points` per boat, all different): greedy by
// distance (the globally shortest remaining boat-point distance first; ties: lowest boat, then
// lowest point index), then improved by swapping the points of two boats, or moving a boat to an
// unused point, while that lowers the sum of the distances (strictly, first improvement in index
// order, until none is left). Unreachable pairs (infinite distance) are used only when nothing
// else is left. Throws std::invalid_argument when there are fewer points than boats.
std::vector<int> assign_points(const std::vector<Vec2>& boats, const std::vector<Vec2>& points,
                               const DistanceFn& distance);

}  // namespace flotilla::planning

// Filled polygons as triangles (world corners), from the core's ear clipping, for the water,
// islands, obstacles and areas. Polygons are small and triangulated once per renderer.
#pragma once

#include <array>
#include <vector>

#include "engine/core/geometry.h"

namespace flotilla::render {

// Triangles covering a simple polygon (either orientation; a repeated closing point is ignored).
// A degenerate polygon (fewer than 3 distinct points) gives none.
std::vector<std::array<Vec2, 3>> polygon_triangles(const Polygon& polygon);

}  // namespace flotilla::render

// Small 2-D geometry on the water plane (metres, ENU x east / y north): polygons for shores,
// islands, obstacles and areas; shared by world validation, physics and path planning.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace flotilla {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// A simple polygon, vertices in order (either orientation), not closed (last != first).
struct Polygon {
  std::vector<Vec2> points;
};

// Signed area: positive for counter-clockwise vertices.
double signed_area(const Polygon& poly);
// Even-odd rule; points on the boundary count as inside.
bool contains(const Polygon& poly, const Vec2& p);
// Proper or touching intersection of segments ab and cd.
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
// The first pair of non-adjacent edges (i, j) that cross, or nullopt for a simple polygon.
// Edge i goes from points[i] to points[i+1 mod n].
std::optional<std::pair<std::size_t, std::size_t>> find_self_intersection(const Polygon& poly);
// Distance from p to segment ab and the closest point on it.
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b, Vec2* closest = nullptr);
// Distance from p to the polygon's boundary.
double distance_to_boundary(const Polygon& poly, const Vec2& p);
// True when segment ab crosses or touches the polygon's boundary or lies inside it.
bool segment_hits_polygon(const Polygon& poly, const Vec2& a, const Vec2& b);
// Triangulates a simple polygon by ear clipping: index triples into poly.points, counter-clockwise.
// Returns fewer than n-2 triangles only for degenerate input.
std::vector<std::array<std::size_t, 3>> triangulate(const Polygon& poly);
// Wrap an angle into (-pi, pi].
double wrap_angle(double a);

}  // namespace flotilla

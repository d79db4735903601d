// Polygon triangles from flotilla::triangulate's index triples.
#include "render/tessellate.h"

namespace flotilla::render {

std::vector<std::array<Vec2, 3>> polygon_triangles(const Polygon& polygon) {
  Polygon p = polygon;
  if (p.points.size() > 1 && p.points.front() == p.points.back()) p.points.pop_back();
  std::vector<std::array<Vec2, 3>> out;
  if (p.points.size() < 3) return out;
  for (const auto& t : triangulate(p)) {
    out.push_back({p.points[t[0]], p.points[t[1]], p.points[t[2]]});
  }
  return out;
}

}  // namespace flotilla::render

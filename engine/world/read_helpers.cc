// Typed reads of points, polygons and bounded numbers for scenario files.
#include "engine/world/read_helpers.h"

#include <cmath>

namespace flotilla::world {

std::string format_point(const Vec2& p) {
  // Appended piece by piece: `"(" + std::string&&` trips GCC 12's bogus -Wrestrict (PR 105651).
  std::string s = "(";
  s += format_number(p.x());
  s += ", ";
  s += format_number(p.y());
  s += ')';
  return s;
}

std::optional<Vec2> read_vec2(const YamlValue& v, DiagnosticSink& sink, const std::string& what) {
  auto xy = v.as_vector(sink, what, 2);
  if (!xy) return std::nullopt;
  return Vec2((*xy)[0], (*xy)[1]);
}

std::optional<PolygonSource> read_polygon(const YamlValue& v, DiagnosticSink& sink,
                                          const std::string& what) {
  if (!v.is_sequence()) {
    sink.error(v.where(), what + " must be a list of [x, y] points",
               "write a polygon as [[x1, y1], [x2, y2], [x3, y3], ...] in metres");
    return std::nullopt;
  }
  PolygonSource out;
  out.where = v.where();
  bool good = true;
  const auto items = v.elements(sink, what);
  for (std::size_t i = 0; i < items.size(); ++i) {
    auto p = read_vec2(items[i], sink, what + "[" + std::to_string(i) + "]");
    if (!p) {
      good = false;
      continue;
    }
    out.polygon.points.push_back(*p);
    out.point_where.push_back(items[i].where());
  }
  if (!good) return std::nullopt;
  const std::size_t n = out.polygon.points.size();
  if (n < 3) {
    sink.error(v.where(), what + " needs at least 3 points, got " + std::to_string(n));
    return std::nullopt;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    if ((out.polygon.points[i] - out.polygon.points[next]).norm() > 1e-9) continue;
    if (next == 0) {
      sink.error(out.point_where[i],
                 what + ": the last point repeats the first " + format_point(out.polygon.points[0]),
                 "polygons close by themselves; leave out the last point");
    } else {
      sink.error(out.point_where[next], what + ": point " + std::to_string(next) +
                                            " repeats point " + std::to_string(i) + " " +
                                            format_point(out.polygon.points[i]));
    }
    return std::nullopt;
  }
  if (auto hit = find_self_intersection(out.polygon)) {
    const auto [i, j] = *hit;
    auto edge = [n](std::size_t e) {
      return "edge " + std::to_string(e) + " (point " + std::to_string(e) + " -> " +
             std::to_string((e + 1) % n) + ")";
    };
    sink.error(out.point_where[i], what + " self-intersects: " + edge(i) + " crosses " + edge(j),
               "list the points in order around the shape; edges may only meet at shared corners");
    return std::nullopt;
  }
  if (std::abs(signed_area(out.polygon)) < 1e-9) {
    sink.error(v.where(), what + " has zero area", "its points all lie on one line");
    return std::nullopt;
  }
  return out;
}

Bounds bounds_of(Bound bound) {
  return bound == Bound::kPositive ? Bounds::positive() : Bounds::non_negative();
}

std::optional<double> read_bounded(LayeredMap& m, const std::string& key, Bound bound,
                                   bool required) {
  return required ? m.required_number(key, bounds_of(bound)) : m.number(key, bounds_of(bound));
}

double read_bounded(LayeredMap& m, const std::string& key, Bound bound, double fallback) {
  return read_bounded(m, key, bound, false).value_or(fallback);
}

}  // namespace flotilla::world

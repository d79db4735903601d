// Polygon predicates used by worlds, physics and planning.
#include "engine/core/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace flotilla {
namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

int sign(double v) {
  return (v > 0.0) - (v < 0.0);
}

}  // namespace

double signed_area(const Polygon& poly) {
  double a = 0.0;
  const auto& p = poly.points;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % n];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

bool contains(const Polygon& poly, const Vec2& p) {
  const auto& v = poly.points;
  const std::size_t n = v.size();
  if (n < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    if (distance_to_segment(p, v[j], v[i]) < 1e-12) return true;
    const bool crosses = (v[i].y() > p.y()) != (v[j].y() > p.y());
    if (crosses) {
      const double x =
          v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int d1 = sign(cross(c, d, a));
  const int d2 = sign(cross(c, d, b));
  const int d3 = sign(cross(a, b, c));
  const int d4 = sign(cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  if (d1 == 0 && on_segment(c, d, a)) return true;
  if (d2 == 0 && on_segment(c, d, b)) return true;
  if (d3 == 0 && on_segment(a, b, c)) return true;
  if (d4 == 0 && on_segment(a, b, d)) return true;
  return false;
}

std::optional<std::pair<std::size_t, std::size_t>> find_self_intersection(const Polygon& poly) {
  const auto& p = poly.points;
  const std::size_t n = p.size();
  if (n < 4) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segments_intersect(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) {
        return std::make_pair(i, j);
      }
    }
  }
  return std::nullopt;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b, Vec2* closest) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const Vec2 q = a + t * ab;
  if (closest) *closest = q;
  return (p - q).norm();
}

double distance_to_boundary(const Polygon& poly, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  const auto& v = poly.points;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    best = std::min(best, distance_to_segment(p, v[i], v[(i + 1) % n]));
  }
  return best;
}

bool segment_hits_polygon(const Polygon& poly, const Vec2& a, const Vec2& b) {
  const auto& v = poly.points;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    if (segments_intersect(a, b, v[i], v[(i + 1) % n])) return true;
  }
  return contains(poly, a) || contains(poly, b);
}

std::vector<std::array<std::size_t, 3>> triangulate(const Polygon& poly) {
  std::vector<std::array<std::size_t, 3>> tris;
  const auto& p = poly.points;
  const std::size_t n = p.size();
  if (n < 3) return tris;
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = signed_area(poly) >= 0.0 ? i : n - 1 - i;
  auto inside_triangle = [](const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& q) {
    return cross(a, b, q) >= 0.0 && cross(b, c, q) >= 0.0 && cross(c, a, q) >= 0.0;
  };
  std::size_t guard = 0;
  while (idx.size() > 3 && guard < 2 * n * n) {
    bool clipped = false;
    for (std::size_t k = 0; k < idx.size(); ++k, ++guard) {
      const std::size_t ia = idx[(k + idx.size() - 1) % idx.size()], ib = idx[k],
                        ic = idx[(k + 1) % idx.size()];
      if (cross(p[ia], p[ib], p[ic]) <= 0.0) continue;  // reflex or degenerate corner
      bool ear = true;
      for (std::size_t m : idx) {
        if (m == ia || m == ib || m == ic) continue;
        if (inside_triangle(p[ia], p[ib], p[ic], p[m])) {
          ear = false;
          break;
        }
      }
      if (!ear) continue;
      tris.push_back({ia, ib, ic});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
      break;
    }
    if (!clipped) break;
  }
  if (idx.size() == 3) tris.push_back({idx[0], idx[1], idx[2]});
  return tris;
}

double wrap_angle(double a) {
  constexpr double kPi = std::numbers::pi;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace flotilla

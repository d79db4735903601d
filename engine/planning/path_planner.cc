// Visibility-graph path planning with clearance over a world's water, islands and obstacles.
#include "engine/planning/path_planner.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace flotilla::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Nodes and snapped points sit this fraction outside the clearance, so that segments between
// them pass the clearance test despite rounding.
constexpr double kMargin = 1e-3;
// Slack of the clearance test itself (metres).
constexpr double kTolerance = 1e-9;
constexpr double kMaxArcStep = std::numbers::pi / 4.0;
constexpr int kSnapRings = 12;       // radii clearance/4 .. 3 clearance
constexpr int kSnapDirections = 32;  // per ring

double cross(const Vec2& u, const Vec2& v) {
  return u.x() * v.y() - u.y() * v.x();
}

Vec2 rotate(const Vec2& v, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// Consecutive duplicate points removed (including last == first).
std::vector<Vec2> dedup(const std::vector<Vec2>& pts) {
  std::vector<Vec2> out;
  for (const Vec2& p : pts) {
    if (out.empty() || out.back() != p) out.push_back(p);
  }
  while (out.size() > 1 && out.back() == out.front()) out.pop_back();
  return out;
}

// The ring's vertices ordered so that the free water is on the left of every edge.
std::vector<Vec2> oriented(const Polygon& poly, bool free_inside) {
  std::vector<Vec2> pts = dedup(poly.points);
  const bool ccw = signed_area(Polygon{pts}) > 0.0;
  if (ccw != free_inside) std::reverse(pts.begin(), pts.end());
  return pts;
}

struct PointKey {
  std::uint64_t x, y;
  bool operator==(const PointKey&) const = default;
};
PointKey key_of(const Vec2& p) {
  return {std::bit_cast<std::uint64_t>(p.x()), std::bit_cast<std::uint64_t>(p.y())};
}
struct PairKey {
  PointKey a, b;
  bool operator==(const PairKey&) const = default;
};
std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h;
}
struct PointKeyHash {
  std::size_t operator()(const PointKey& k) const { return mix(mix(0, k.x), k.y); }
};
struct PairKeyHash {
  std::size_t operator()(const PairKey& k) const {
    return mix(mix(mix(mix(0, k.a.x), k.a.y), k.b.x), k.b.y);
  }
};

// Distance between segments ab and cd (0 when they touch or cross).
double segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segments_intersect(a, b, c, d)) return 0.0;
  return std::min({distance_to_segment(a, c, d), distance_to_segment(b, c, d),
                   distance_to_segment(c, a, b), distance_to_segment(d, a, b)});
}

}  // namespace

// What a query learns about one endpoint, and the distances already asked.
struct PathPlanner::Cache {
  struct PointInfo {
    bool in_water = false;
    std::optional<Vec2> free_point;  // the point itself when free, else its snapped point
    bool visibility_known = false;
    std::vector<std::pair<int, double>> visible;  // graph nodes seen from free_point, and distance
  };
  static constexpr std::size_t kMaxEntries = 200000;  // cleared beyond this (memory bound)

  std::mutex mutex;
  std::unordered_map<PointKey, PointInfo, PointKeyHash> points;
  std::unordered_map<PairKey, double, PairKeyHash> distances;
};

PathPlanner::PathPlanner(const world::WorldSpec& world, PlannerOptions options)
    : options_(options), world_name_(world.name), cache_(std::make_unique<Cache>()) {
  if (!(std::isfinite(options_.clearance_m) && options_.clearance_m > 0.0)) {
    std::ostringstream msg;
    msg << "path planner: clearance_m must be a positive number of metres, got "
        << options_.clearance_m;
    throw std::invalid_argument(msg.str());
  }
  water_ = Polygon{oriented(world.water, true)};
  for (const auto& o : world.islands) solids_.push_back(Polygon{oriented(o.polygon, false)});
  for (const auto& o : world.obstacles) solids_.push_back(Polygon{oriented(o.polygon, false)});

  auto add_edges = [this](const Polygon& poly) {
    const auto& p = poly.points;
    for (std::size_t i = 0, n = p.size(); n >= 2 && i < n; ++i) {
      const Vec2& a = p[i];
      const Vec2& b = p[(i + 1) % n];
      edges_.push_back(Edge{a, b, a.cwiseMin(b), a.cwiseMax(b)});
    }
  };
  add_edges(water_);
  for (const auto& s : solids_) add_edges(s);
  if (!water_.points.empty()) {
    water_lo_ = water_hi_ = water_.points.front();
    for (const Vec2& p : water_.points) {
      water_lo_ = water_lo_.cwiseMin(p);
      water_hi_ = water_hi_.cwiseMax(p);
    }
  }
  build_graph();
}

PathPlanner::~PathPlanner() = default;
PathPlanner::PathPlanner(PathPlanner&&) noexcept = default;
PathPlanner& PathPlanner::operator=(PathPlanner&&) noexcept = default;

void PathPlanner::build_graph() {
  const double c = options_.clearance_m * (1.0 + kMargin);
  // Nodes: the corners of a polygon circumscribing the clearance circle at each corner where the
  // boundary turns right (free water on the left), i.e. where paths bend around land.
  auto add_corner_nodes = [&](const Polygon& poly) {
    const auto& p = poly.points;
    const std::size_t n = p.size();
    if (n < 3) return;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& v = p[i];
      const Vec2 d1 = (v - p[(i + n - 1) % n]).normalized();
      const Vec2 d2 = (p[(i + 1) % n] - v).normalized();
      const double turn = cross(d1, d2);
      if (turn >= -1e-12) continue;                      // straight or bending away from the land
      const double phi = std::atan2(-turn, d1.dot(d2));  // exterior angle, in (0, pi)
      const int k = static_cast<int>(std::ceil(phi / kMaxArcStep - 1e-9));
      const double step = phi / k;
      const Vec2 n1(-d1.y(), d1.x());  // the incoming edge's normal into the free water
      const double radius = c / std::cos(step / 2.0);
      for (int j = 0; j < k; ++j) {
        const Vec2 node = v + radius * rotate(n1, -(step / 2.0 + j * step));
        if (is_free(node)) nodes_.push_back(node);
      }
    }
  };
  add_corner_nodes(water_);
  for (const auto& s : solids_) add_corner_nodes(s);

  // Visibility graph and all-pairs shortest paths (Floyd-Warshall; strict < keeps it
  // deterministic).
  const std::size_t n = nodes_.size();
  node_dist_.assign(n * n, kInf);
  node_next_.assign(n * n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    node_dist_[i * n + i] = 0.0;
    node_next_[i * n + i] = static_cast<int>(i);
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!segment_keeps(nodes_[i], nodes_[j], options_.clearance_m)) continue;
      const double len = (nodes_[i] - nodes_[j]).norm();
      node_dist_[i * n + j] = node_dist_[j * n + i] = len;
      node_next_[i * n + j] = static_cast<int>(j);
      node_next_[j * n + i] = static_cast<int>(i);
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const double dik = node_dist_[i * n + k];
      if (dik == kInf) continue;
      for (std::size_t j = 0; j < n; ++j) {
        const double via = dik + node_dist_[k * n + j];
        if (via < node_dist_[i * n + j]) {
          node_dist_[i * n + j] = via;
          node_next_[i * n + j] = node_next_[i * n + k];
        }
      }
    }
  }
}

bool PathPlanner::in_water(const Vec2& p) const {
  if (!contains(water_, p)) return false;
  for (const auto& s : solids_) {
    if (contains(s, p)) return false;
  }
  return true;
}

double PathPlanner::clearance_at(const Vec2& p, const Edge** nearest) const {
  double best = kInf;
  for (const Edge& e : edges_) {
    const double d = distance_to_segment(p, e.a, e.b);
    if (d < best) {
      best = d;
      if (nearest) *nearest = &e;
    }
  }
  return best;
}

bool PathPlanner::is_free(const Vec2& p) const {
  return in_water(p) && clearance_at(p) >= options_.clearance_m - kTolerance;
}

bool PathPlanner::segment_keeps(const Vec2& a, const Vec2& b, double clearance_m) const {
  const Vec2 lo = a.cwiseMin(b).array() - clearance_m;
  const Vec2 hi = a.cwiseMax(b).array() + clearance_m;
  for (const Edge& e : edges_) {
    if (e.hi.x() < lo.x() || e.lo.x() > hi.x() || e.hi.y() < lo.y() || e.lo.y() > hi.y()) continue;
    if (segment_distance(a, b, e.a, e.b) < clearance_m - kTolerance) return false;
  }
  return true;
}

bool PathPlanner::segment_is_free(const Vec2& a, const Vec2& b) const {
  return in_water(a) && segment_keeps(a, b, options_.clearance_m);
}

bool PathPlanner::segment_stays_in_water(const Vec2& a, const Vec2& b) const {
  // Start a hair away from `a`, which may lie on the shoreline itself.
  const Vec2 start = a + 1e-9 * (b - a);
  const Vec2 lo = start.cwiseMin(b), hi = start.cwiseMax(b);
  for (const Edge& e : edges_) {
    if (e.hi.x() < lo.x() || e.lo.x() > hi.x() || e.hi.y() < lo.y() || e.lo.y() > hi.y()) continue;
    if (segments_intersect(start, b, e.a, e.b)) return false;
  }
  return in_water(b);
}

std::optional<Vec2> PathPlanner::snap(const Vec2& p) const {
  const double c = options_.clearance_m * (1.0 + kMargin);
  auto accept = [&](const Vec2& q) { return is_free(q) && segment_stays_in_water(p, q); };
  // First choice: straight away from the nearest edge, just far enough.
  const Edge* nearest = nullptr;
  const double d = clearance_at(p, &nearest);
  if (nearest) {
    Vec2 foot;
    distance_to_segment(p, nearest->a, nearest->b, &foot);
    Vec2 away = p - foot;
    if (away.norm() < 1e-12) {
      const Vec2 t = (nearest->b - nearest->a).normalized();
      away = Vec2(-t.y(), t.x());
    }
    const Vec2 q = p + away.normalized() * (c - d);
    if (accept(q)) return q;
  }
  for (int ring = 1; ring <= kSnapRings; ++ring) {
    const double r = c * ring / 4.0;
    for (int k = 0; k < kSnapDirections; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / kSnapDirections;
      const Vec2 q = p + r * Vec2(std::cos(angle), std::sin(angle));
      if (accept(q)) return q;
    }
  }
  return std::nullopt;
}

std::optional<std::vector<Vec2>> PathPlanner::plan_locked(const Vec2& from, const Vec2& to,
                                                          Cache& cache) const {
  if (cache.points.size() > Cache::kMaxEntries) cache.points.clear();
  auto info = [&](const Vec2& p) -> Cache::PointInfo& {
    auto [it, inserted] = cache.points.try_emplace(key_of(p));
    if (inserted) {
      it->second.in_water = in_water(p);
      if (it->second.in_water) {
        it->second.free_point =
            clearance_at(p) >= options_.clearance_m - kTolerance ? std::optional<Vec2>(p) : snap(p);
      }
    }
    return it->second;
  };
  auto visible = [&](Cache::PointInfo& pi) -> const std::vector<std::pair<int, double>>& {
    if (!pi.visibility_known) {
      pi.visibility_known = true;
      for (std::size_t i = 0; i < nodes_.size(); ++i) {
        if (segment_keeps(*pi.free_point, nodes_[i], options_.clearance_m)) {
          pi.visible.emplace_back(static_cast<int>(i), (*pi.free_point - nodes_[i]).norm());
        }
      }
    }
    return pi.visible;
  };

  Cache::PointInfo& fi = info(from);
  Cache::PointInfo& ti = info(to);
  if (!fi.in_water || !ti.in_water) return std::nullopt;
  if (from == to) return std::vector<Vec2>{to};
  if (!fi.free_point || !ti.free_point) return std::nullopt;
  const Vec2 a = *fi.free_point;
  const Vec2 b = *ti.free_point;

  std::vector<Vec2> path;
  auto push = [&path, &from](const Vec2& p) {
    if ((path.empty() ? from : path.back()) != p) path.push_back(p);
  };
  push(a);
  if (!segment_keeps(a, b, options_.clearance_m)) {
    const auto& va = visible(fi);
    const auto& vb = visible(ti);
    const std::size_t n = nodes_.size();
    double best = kInf;
    int bi = -1, bj = -1;
    for (const auto& [i, di] : va) {
      for (const auto& [j, dj] : vb) {
        const double total =
            di + node_dist_[static_cast<std::size_t>(i) * n + static_cast<std::size_t>(j)] + dj;
        if (total < best) {
          best = total;
          bi = i;
          bj = j;
        }
      }
    }
    if (bi < 0) return std::nullopt;
    for (int k = bi; k != bj;
         k = node_next_[static_cast<std::size_t>(k) * n + static_cast<std::size_t>(bj)]) {
      push(nodes_[static_cast<std::size_t>(k)]);
    }
    push(nodes_[static_cast<std::size_t>(bj)]);
  }
  push(b);
  push(to);
  if (path.empty()) path.push_back(to);  // a snapped from == to cannot happen, but stay total
  return path;
}

std::optional<std::vector<Vec2>> PathPlanner::plan(const Vec2& from, const Vec2& to) const {
  std::lock_guard<std::mutex> lock(cache_->mutex);
  return plan_locked(from, to, *cache_);
}

double PathPlanner::distance(const Vec2& from, const Vec2& to) const {
  std::lock_guard<std::mutex> lock(cache_->mutex);
  Cache& cache = *cache_;
  if (cache.distances.size() > Cache::kMaxEntries) cache.distances.clear();
  const PairKey key{key_of(from), key_of(to)};
  if (auto it = cache.distances.find(key); it != cache.distances.end()) return it->second;
  double length = kInf;
  if (auto path = plan_locked(from, to, cache)) {
    length = 0.0;
    Vec2 prev = from;
    for (const Vec2& p : *path) {
      length += (p - prev).norm();
      prev = p;
    }
  }
  cache.distances.emplace(key, length);
  return length;
}

std::optional<std::vector<Vec2>> PathPlanner::plan_tour(const Vec2& start,
                                                        const std::vector<Vec2>& stops) const {
  std::vector<Vec2> tour;
  Vec2 at = start;
  for (const Vec2& stop : stops) {
    auto leg = plan(at, stop);
    if (!leg) return std::nullopt;
    tour.insert(tour.end(), leg->begin(), leg->end());
    at = stop;
  }
  return tour;
}

}  // namespace flotilla::planning

// Collision-free paths on the water: straight lines where the water is open, otherwise shortest
// polylines around islands, obstacles and shore corners (visibility graph with clearance).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/geometry.h"
#include "engine/world/world_spec.h"

namespace flotilla::planning {

struct PlannerOptions {
  double clearance_m = 3.0;  // distance kept from shores, islands, obstacles; must be > 0
};

// Plans in the free water: inside the world's water polygon, outside its islands and obstacles, and
// at least `clearance_m` from all their edges (named areas are not obstacles).
//
// Method: every corner where the free water bends around land (convex island/obstacle corners,
// reflex shoreline corners) gets 1..4 nodes on the clearance-offset of the corner (the corners of a
// polygon circumscribing the clearance circle, at most 45 degrees apart, 0.1% outside it). Nodes
// that are not free are dropped. The visibility graph between them and its all-pairs shortest
// paths are computed once, in the constructor (O(N^2 M + N^3) for N nodes and M boundary edges).
// A query is a straight line when that keeps the clearance, otherwise the best connection through
// the graph. Paths are shortest up to the polygonal approximation of the clearance arcs (a few
// per mille longer than the exact shortest path); in passages where the offset nodes of a corner
// are dropped the path may be longer than necessary or missing.
//
// Endpoints within the clearance (a boat at a jetty, a location near the shore) but in the water
// are snapped: the path first leaves (or finally reaches) the endpoint by one short straight
// "escape" leg that only has to stay in the water, to the nearest free point found on rings of
// radius clearance/4 .. 3 clearance (32 directions each; first the point straight away from the
// nearest edge). Only these legs come closer than the clearance to land. Points on the outer
// shoreline count as water, points on an island's or obstacle's edge as land.
//
// Thread-safe: queries are const; the caches behind them are guarded by a mutex. Movable, not
// copyable.
class PathPlanner {
 public:
  // Throws std::invalid_argument when options.clearance_m is not a positive finite number.
  explicit PathPlanner(const world::WorldSpec& world, PlannerOptions options = {});
  ~PathPlanner();
  PathPlanner(PathPlanner&&) noexcept;
  PathPlanner& operator=(PathPlanner&&) noexcept;
  PathPlanner(const PathPlanner&) = delete;
  PathPlanner& operator=(const PathPlanner&) = delete;

  // Shortest collision-free polyline from `from` to `to` (see the class comment). The points
  // exclude `from` and end with `to`; {to} when from == to. std::nullopt when no path exists: an
  // endpoint on land or outside the water, an endpoint with no free point within 3 clearances, or
  // `to` not connected to `from` by free water.
  std::optional<std::vector<Vec2>> plan(const Vec2& from, const Vec2& to) const;
  // Length of plan(from, to) in metres; +infinity when there is none. Cached per (from, to).
  double distance(const Vec2& from, const Vec2& to) const;
  // Concatenated path from `start` through `stops` in order: each leg as plan() gives it, so every
  // stop appears in the result (twice in a row only where a stop repeats its predecessor).
  // std::nullopt when any leg has no path; an empty vector for no stops.
  std::optional<std::vector<Vec2>> plan_tour(const Vec2& start,
                                             const std::vector<Vec2>& stops) const;
  // Inside the water, outside islands and obstacles, and at least clearance_m from every edge.
  bool is_free(const Vec2& p) const;
  // Inside the water and outside islands and obstacles (clearance not required).
  bool in_water(const Vec2& p) const;
  // True when the straight segment ab keeps the clearance everywhere (a and b free included).
  bool segment_is_free(const Vec2& a, const Vec2& b) const;

  const PlannerOptions& options() const { return options_; }
  const std::string& world_name() const { return world_name_; }
  // Axis-aligned bounding box of the water polygon (lo, hi corners).
  const Vec2& water_lo() const { return water_lo_; }
  const Vec2& water_hi() const { return water_hi_; }
  // The visibility-graph nodes (for tests and diagnostics).
  const std::vector<Vec2>& graph_nodes() const { return nodes_; }

 private:
  struct Edge {
    Vec2 a, b;    // the free water is on the left of a -> b
    Vec2 lo, hi;  // bounding box
  };
  struct Cache;

  double clearance_at(const Vec2& p, const Edge** nearest = nullptr) const;
  bool segment_keeps(const Vec2& a, const Vec2& b, double clearance_m) const;
  bool segment_stays_in_water(const Vec2& a, const Vec2& b) const;
  std::optional<Vec2> snap(const Vec2& p) const;
  void build_graph();
  std::optional<std::vector<Vec2>> plan_locked(const Vec2& from, const Vec2& to,
                                               Cache& cache) const;

  PlannerOptions options_;
  std::string world_name_;
  Polygon water_;
  std::vector<Polygon> solids_;  // islands, then obstacles
  std::vector<Edge> edges_;
  Vec2 water_lo_{0.0, 0.0}, water_hi_{0.0, 0.0};
  std::vector<Vec2> nodes_;
  std::vector<double> node_dist_;  // all-pairs shortest distance, nodes_.size()^2, row-major
  std::vector<int> node_next_;     // next node on the shortest path i -> j, -1 when none
  std::unique_ptr<Cache> cache_;
};

}  // namespace flotilla::planning

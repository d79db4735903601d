// Islands inside the water, points on the water, and coverage of the current grid.
#include "engine/world/world_validator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/world/read_helpers.h"

namespace flotilla::world {
namespace {

void check_island(const WorldSpec& world, const Obstacle& island, const PolygonSource& src,
                  DiagnosticSink& sink) {
  const auto& pts = island.polygon.points;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!contains(world.water, pts[i])) {
      sink.error(src.point_where[i],
                 "island '" + island.name + "' is not inside the water area: point " +
                     std::to_string(i) + " " + format_point(pts[i]) + " is outside",
                 "islands are land inside world.water; use obstacles for land on the shore");
      return;
    }
  }
  const auto& shore = world.water.points;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (std::size_t j = 0; j < shore.size(); ++j) {
      if (segments_intersect(pts[i], pts[(i + 1) % pts.size()], shore[j],
                             shore[(j + 1) % shore.size()])) {
        sink.error(src.point_where[i],
                   "island '" + island.name + "' crosses the shore: its edge " + std::to_string(i) +
                       " meets edge " + std::to_string(j) + " of world.water",
                   "islands are land inside world.water; use obstacles for land on the shore");
        return;
      }
    }
  }
}

void check_on_water(const WorldSpec& world, const NamedPoint& p, const std::string& kind,
                    DiagnosticSink& sink) {
  if (auto why = land_reason(world, p.position_m)) {
    sink.error(p.where,
               kind + " '" + p.name + "' is on land: " + format_point(p.position_m) + " is " + *why,
               "move it onto the water; the nearest shore is " +
                   format_number(distance_to_land(world, p.position_m)) + " m away");
  }
}

// Bounding box of a polygon: min and max corners.
std::pair<Vec2, Vec2> bounds(const Polygon& poly) {
  Vec2 lo = poly.points.front(), hi = poly.points.front();
  for (const Vec2& p : poly.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

void check_grid_coverage(const WorldSpec& world, const WorldSources& sources,
                         DiagnosticSink& sink) {
  const auto* grid = std::get_if<GridCurrent>(&world.current.field);
  if (!grid || grid->nx < 2 || world.water.points.empty()) return;
  const auto [lo, hi] = bounds(world.water);
  const Vec2 g_lo = grid->origin_m;
  const Vec2 g_hi = g_lo + grid->spacing_m * Vec2(grid->nx - 1, grid->ny - 1);
  if (lo.x() < g_lo.x() || lo.y() < g_lo.y() || hi.x() > g_hi.x() || hi.y() > g_hi.y()) {
    sink.warning(sources.current_where,
                 "the current grid " + format_point(g_lo) + " - " + format_point(g_hi) +
                     " does not cover the water area " + format_point(lo) + " - " +
                     format_point(hi),
                 "outside the grid the nearest edge sample is used");
  }
}

}  // namespace

std::optional<std::string> land_reason(const WorldSpec& world, const Vec2& p) {
  if (world.water.points.size() >= 3 && !contains(world.water, p)) {
    return std::string("outside the water area");
  }
  for (const Obstacle& o : world.islands) {
    if (contains(o.polygon, p)) return "inside island '" + o.name + "'";
  }
  for (const Obstacle& o : world.obstacles) {
    if (contains(o.polygon, p)) return "inside obstacle '" + o.name + "'";
  }
  return std::nullopt;
}

double distance_to_land(const WorldSpec& world, const Vec2& p) {
  double d = world.water.points.size() >= 3 ? distance_to_boundary(world.water, p)
                                            : std::numeric_limits<double>::infinity();
  for (const Obstacle& o : world.islands) d = std::min(d, distance_to_boundary(o.polygon, p));
  for (const Obstacle& o : world.obstacles) d = std::min(d, distance_to_boundary(o.polygon, p));
  return d;
}

void validate_world(const WorldSpec& world, const WorldSources& sources, DiagnosticSink& sink) {
  if (sources.water) {
    for (std::size_t i = 0; i < world.islands.size(); ++i) {
      check_island(world, world.islands[i], sources.islands[i], sink);
    }
    for (const Obstacle& o : world.obstacles) {
      const bool any_inside = std::any_of(o.polygon.points.begin(), o.polygon.points.end(),
                                          [&](const Vec2& p) { return contains(world.water, p); });
      if (!any_inside) {
        sink.warning(o.where, "obstacle '" + o.name + "' lies outside the water area",
                     "it can never be hit; remove it or fix its coordinates");
      }
    }
  }
  for (const NamedPoint& p : world.recharge_stations) {
    check_on_water(world, p, "recharge station", sink);
  }
  for (const NamedPoint& p : world.assembly_points)
    check_on_water(world, p, "assembly point", sink);
  for (const NamedPoint& p : world.locations) check_on_water(world, p, "location", sink);
  check_grid_coverage(world, sources, sink);
}

}  // namespace flotilla::world

// Small typed reads shared by the scenario section readers: points, polygons (with per-point
// locations for messages), bounded numbers and number formatting for diagnostics.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/core/geometry.h"
#include "engine/core/yaml_reader.h"
#include "engine/world/layered_yaml.h"

namespace flotilla::world {

// A polygon as read, with where each vertex was written (for "point 3 is outside" messages).
struct PolygonSource {
  Polygon polygon;
  SourceLocation where;
  std::vector<SourceLocation> point_where;
};

using flotilla::format_number;  // "12.5", "-3", "0.004" (engine/core/diagnostics.h)
// "(12.5, -3)".
std::string format_point(const Vec2& p);

// [x, y] in metres.
std::optional<Vec2> read_vec2(const YamlValue& v, DiagnosticSink& sink, const std::string& what);

// A list of at least 3 [x, y] points that forms a simple polygon of non-zero area; shape errors are
// reported and give nullopt, so later checks do not cascade from a broken polygon.
std::optional<PolygonSource> read_polygon(const YamlValue& v, DiagnosticSink& sink,
                                          const std::string& what);

// Optional number checked against a bound: "<what> must be > 0, got -1" at the value. Times, rates
// and counts use LayeredMap::number / integer with the bounds of sim_limits.h instead.
enum class Bound { kPositive, kNonNegative };
Bounds bounds_of(Bound bound);
std::optional<double> read_bounded(LayeredMap& m, const std::string& key, Bound bound,
                                   bool required);
double read_bounded(LayeredMap& m, const std::string& key, Bound bound, double fallback);

}  // namespace flotilla::world

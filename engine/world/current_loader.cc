// The current field variants (uniform, river, vortex, grid), their time variation, and the wind.
#include "engine/world/current_loader.h"

#include <numbers>

#include "engine/core/file_io.h"
#include "engine/world/grid_csv.h"
#include "engine/world/read_helpers.h"
#include "engine/world/sim_limits.h"

namespace flotilla::world {
namespace {

std::optional<Vec2> required_vec2(LayeredMap& m, const std::string& key) {
  LayeredValue v = m.required(key);
  if (!v.defined()) return std::nullopt;
  return read_vec2(v.top(), m.sink(), m.child(key));
}

std::optional<Vec2> optional_vec2(LayeredMap& m, const std::string& key) {
  LayeredValue v = m.get(key);
  if (!v.defined()) return std::nullopt;
  return read_vec2(v.top(), m.sink(), m.child(key));
}

UniformCurrent read_uniform(LayeredMap& m) {
  UniformCurrent c;
  if (auto v = required_vec2(m, "velocity_mps")) c.velocity_mps = *v;
  return c;
}

RiverCurrent read_river(LayeredMap& m) {
  RiverCurrent c;
  auto from = required_vec2(m, "from");
  auto to = required_vec2(m, "to");
  if (from) c.from_m = *from;
  if (to) c.to_m = *to;
  if (from && to && (*to - *from).norm() < 1e-9) {
    m.sink().error(m.get("to").where(), m.child("to") + " must differ from " + m.child("from"),
                   "from -> to gives the direction of the flow along the channel's centre line");
  }
  c.half_width_m = read_bounded(m, "half_width_m", Bound::kPositive, true).value_or(c.half_width_m);
  c.max_speed_mps =
      read_bounded(m, "max_speed_mps", Bound::kNonNegative, true).value_or(c.max_speed_mps);
  return c;
}

VortexCurrent read_vortex(LayeredMap& m) {
  VortexCurrent c;
  if (auto v = required_vec2(m, "centre")) c.centre_m = *v;
  c.core_radius_m =
      read_bounded(m, "core_radius_m", Bound::kPositive, true).value_or(c.core_radius_m);
  c.max_speed_mps = m.required_double("max_speed_mps").value_or(c.max_speed_mps);
  return c;
}

std::optional<GridCurrent> read_grid(LayeredMap& m) {
  LayeredValue file = m.required("file");
  if (!file.defined()) return std::nullopt;
  auto rel = file.top().as_string(m.sink(), m.child("file"));
  if (!rel) return std::nullopt;
  const std::string path = resolve_relative(file.top().path(), *rel);
  auto text = read_file(path);
  if (!text) {
    m.sink().error(file.where(), "current grid file '" + *rel + "' not found",
                   "resolved to '" + path + "'; paths are relative to the file that names them");
    return std::nullopt;
  }
  return parse_grid_csv(*text, path, m.sink());
}

std::optional<TimeVariation> read_variation(const LayeredValue& value, DiagnosticSink& sink) {
  LayeredMap m(value, sink, "world.current.variation");
  if (!m.ok()) return std::nullopt;
  TimeVariation t;
  t.amplitude = read_bounded(m, "amplitude", Bound::kNonNegative, true).value_or(0.0);
  t.period_s = m.required_number("period_s", period_bounds()).value_or(t.period_s);
  auto deg = m.optional_double("phase_deg");
  auto rad = m.optional_double("phase_rad");
  if (deg && rad) {
    sink.error(m.get("phase_rad").where(), "give either phase_deg or phase_rad, not both");
  }
  if (deg) t.phase_rad = *deg * std::numbers::pi / 180.0;
  if (rad) t.phase_rad = *rad;
  m.finish();
  return t;
}

}  // namespace

CurrentSpec read_current(const LayeredValue& value, DiagnosticSink& sink) {
  CurrentSpec spec;
  if (!value.defined()) return spec;
  LayeredMap m(value, sink, "world.current");
  if (!m.ok()) return spec;
  std::optional<std::string> type;
  if (m.required("type").defined()) {
    type = m.choice<std::string>(
        "type", "current type",
        {{"uniform", "uniform"}, {"river", "river"}, {"vortex", "vortex"}, {"grid", "grid"}});
  }
  if (type == "uniform") {
    spec.field = read_uniform(m);
  } else if (type == "river") {
    spec.field = read_river(m);
  } else if (type == "vortex") {
    spec.field = read_vortex(m);
  } else if (type == "grid") {
    if (auto g = read_grid(m)) spec.field = std::move(*g);
  } else {
    // The keys depend on the type: without a valid type, do not report them as unknown.
    m.allow({"velocity_mps", "from", "to", "half_width_m", "max_speed_mps", "centre",
             "core_radius_m", "file"});
  }
  LayeredValue variation = m.get("variation");
  if (variation.defined()) spec.variation = read_variation(variation, sink);
  m.finish();
  return spec;
}

WindSpec read_wind(const LayeredValue& value, DiagnosticSink& sink) {
  WindSpec spec;
  if (!value.defined()) return spec;
  LayeredMap m(value, sink, "world.wind");
  if (!m.ok()) return spec;
  if (auto v = optional_vec2(m, "velocity_mps")) spec.mean_velocity_mps = *v;
  spec.gust_stddev_mps =
      read_bounded(m, "gust_stddev_mps", Bound::kNonNegative, spec.gust_stddev_mps);
  spec.gust_time_constant_s =
      m.number("gust_time_constant_s", period_bounds(), spec.gust_time_constant_s);
  m.finish();
  return spec;
}

}  // namespace flotilla::world

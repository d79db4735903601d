// The boats of a scenario: name, model file, start pose on the water, initial battery.
#include <numbers>

#include "engine/core/file_io.h"
#include "engine/world/name_registry.h"
#include "engine/world/read_helpers.h"
#include "engine/world/scenario_sections.h"
#include "engine/world/world_validator.h"

namespace flotilla::world {
namespace {

// A boat's hull is about 1 m long: closer than this to land it starts touching the shore.
constexpr double kShoreClearance_m = 1.0;

std::optional<std::string> read_model(LayeredMap& m) {
  LayeredValue v = m.required("model");
  if (!v.defined()) return std::nullopt;
  auto rel = v.top().as_string(m.sink(), m.child("model"));
  if (!rel) return std::nullopt;
  const std::string path = resolve_relative(v.top().path(), *rel);
  if (!file_exists(path)) {
    m.sink().error(v.where(), "model file '" + *rel + "' not found",
                   "resolved to '" + path + "'; paths are relative to the file that names them");
    return std::nullopt;
  }
  return path;
}

double read_yaw(LayeredMap& m) {
  auto deg = m.optional_double("yaw_deg");
  auto rad = m.optional_double("yaw_rad");
  if (deg && rad) {
    m.sink().error(m.get("yaw_rad").where(), "give either yaw_deg or yaw_rad, not both");
  }
  if (rad) return *rad;
  if (deg) return *deg * std::numbers::pi / 180.0;
  return 0.0;
}

std::optional<BoatSpec> read_boat(const YamlValue& v, const WorldSpec& world,
                                  const std::string& what, DiagnosticSink& sink) {
  LayeredMap m(LayeredValue(v), sink, what);
  if (!m.ok()) return std::nullopt;
  BoatSpec b;
  b.where = v.where();
  auto name = m.required_string("name");
  auto model = read_model(m);
  LayeredValue pos = m.required("position");
  std::optional<Vec2> xy;
  if (pos.defined()) xy = read_vec2(pos.top(), sink, m.child("position"));
  b.yaw_rad = read_yaw(m);
  b.battery_fraction = m.number(
      "battery_fraction",
      Bounds::in(0.0, 1.0).with_hint("the initial charge as a fraction of the battery's capacity"),
      b.battery_fraction);
  m.finish();
  if (!name || !model || !xy) return std::nullopt;
  b.name = *name;
  b.model_path = *model;
  b.position_m = *xy;
  if (auto why = land_reason(world, b.position_m)) {
    sink.error(
        pos.where(),
        "boat '" + b.name + "' starts on land: " + format_point(b.position_m) + " is " + *why,
        "move it onto the water; the nearest shore is " +
            format_number(distance_to_land(world, b.position_m)) + " m away");
  } else if (distance_to_land(world, b.position_m) < kShoreClearance_m) {
    sink.warning(pos.where(), "boat '" + b.name + "' starts " +
                                  format_number(distance_to_land(world, b.position_m)) +
                                  " m from land and may touch it at once");
  }
  return b;
}

}  // namespace

std::vector<BoatSpec> read_boats(const LayeredValue& value, const WorldSpec& world,
                                 DiagnosticSink& sink) {
  std::vector<BoatSpec> boats;
  if (!value.defined()) return boats;
  const auto items = value.top().elements(sink, "boats");
  if (value.top().is_sequence() && items.empty()) {
    sink.error(value.where(), "the scenario has no boats", "add at least one entry to boats:");
  }
  NameRegistry names("boat");
  for (std::size_t i = 0; i < items.size(); ++i) {
    auto b = read_boat(items[i], world, "boats[" + std::to_string(i) + "]", sink);
    if (!b || !names.add(b->name, "boat '" + b->name + "'", b->where, sink)) continue;
    for (const BoatSpec& other : boats) {
      const double d = (other.position_m - b->position_m).norm();
      if (d < 1.0) {
        sink.warning(b->where, "boats '" + other.name + "' and '" + b->name + "' start " +
                                   format_number(d) + " m apart and will collide at once");
      }
    }
    boats.push_back(std::move(*b));
  }
  return boats;
}

}  // namespace flotilla::world

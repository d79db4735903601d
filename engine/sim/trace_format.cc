// Trace record layout, JSON conversions and interpolation between samples.
#include <algorithm>
#include <cmath>

#include "engine/core/geometry.h"
#include "engine/sim/trace_json.h"

namespace flotilla::sim {

using nlohmann::json;

const std::vector<std::string>& trace_sample_fields() {
  static const std::vector<std::string> kFields = {"x_m",           "y_m",
                                                   "z_m",           "roll_rad",
                                                   "pitch_rad",     "yaw_rad",
                                                   "vx_mps",        "vy_mps",
                                                   "vz_mps",        "p_radps",
                                                   "q_radps",       "r_radps",
                                                   "speed_mps",     "thrust0_n",
                                                   "thrust1_n",     "fan0_rps",
                                                   "fan1_rps",      "vector_angle_rad",
                                                   "battery_level", "battery_fraction",
                                                   "mode"};
  return kFields;
}

namespace {

json vec(const Vec2& v) {
  return json::array({v.x(), v.y()});
}
Vec2 vec(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}

json poly(const Polygon& p) {
  json a = json::array();
  for (const auto& q : p.points) a.push_back(vec(q));
  return a;
}
Polygon poly(const json& j) {
  Polygon p;
  for (const auto& q : j) p.points.push_back(vec(q));
  return p;
}

json points(const std::vector<world::NamedPoint>& ps) {
  json a = json::array();
  for (const auto& p : ps) a.push_back({{"name", p.name}, {"position", vec(p.position_m)}});
  return a;
}
std::vector<world::NamedPoint> points(const json& j) {
  std::vector<world::NamedPoint> out;
  for (const auto& p : j)
    out.push_back({p.at("name").get<std::string>(), vec(p.at("position")), {}});
  return out;
}

json obstacles(const std::vector<world::Obstacle>& os) {
  json a = json::array();
  for (const auto& o : os) a.push_back({{"name", o.name}, {"polygon", poly(o.polygon)}});
  return a;
}
std::vector<world::Obstacle> obstacles(const json& j) {
  std::vector<world::Obstacle> out;
  for (const auto& o : j)
    out.push_back({o.at("name").get<std::string>(), poly(o.at("polygon")), {}});
  return out;
}

json current_to_json(const world::CurrentSpec& c) {
  json j = std::visit(
      [](const auto& f) -> json {
        using T = std::decay_t<decltype(f)>;
        if constexpr (std::is_same_v<T, world::UniformCurrent>) {
          return {{"type", "uniform"}, {"velocity_mps", vec(f.velocity_mps)}};
        } else if constexpr (std::is_same_v<T, world::RiverCurrent>) {
          return {{"type", "river"},
                  {"from_m", vec(f.from_m)},
                  {"to_m", vec(f.to_m)},
                  {"half_width_m", f.half_width_m},
                  {"max_speed_mps", f.max_speed_mps}};
        } else if constexpr (std::is_same_v<T, world::VortexCurrent>) {
          return {{"type", "vortex"},
                  {"centre_m", vec(f.centre_m)},
                  {"core_radius_m", f.core_radius_m},
                  {"max_speed_mps", f.max_speed_mps}};
        } else {
          json s = json::array();
          for (const auto& v : f.samples) s.push_back(vec(v));
          return {{"type", "grid"},
                  {"source", f.source_path},
                  {"origin_m", vec(f.origin_m)},
                  {"spacing_m", f.spacing_m},
                  {"nx", f.nx},
                  {"ny", f.ny},
                  {"samples", s}};
        }
      },
      c.field);
  if (c.variation) {
    j["variation"] = {{"amplitude", c.variation->amplitude},
                      {"period_s", c.variation->period_s},
                      {"phase_rad", c.variation->phase_rad}};
  }
  return j;
}

world::CurrentSpec current_from_json(const json& j) {
  world::CurrentSpec c;
  const std::string type = j.at("type").get<std::string>();
  if (type == "uniform") {
    c.field = world::UniformCurrent{vec(j.at("velocity_mps"))};
  } else if (type == "river") {
    c.field = world::RiverCurrent{vec(j.at("from_m")), vec(j.at("to_m")),
                                  j.at("half_width_m").get<double>(),
                                  j.at("max_speed_mps").get<double>()};
  } else if (type == "vortex") {
    c.field = world::VortexCurrent{vec(j.at("centre_m")), j.at("core_radius_m").get<double>(),
                                   j.at("max_speed_mps").get<double>()};
  } else if (type == "grid") {
    world::GridCurrent g;
    g.source_path = j.at("source").get<std::string>();
    g.origin_m = vec(j.at("origin_m"));
    g.spacing_m = j.at("spacing_m").get<double>();
    g.nx = j.at("nx").get<int>();
    g.ny = j.at("ny").get<int>();
    for (const auto& v : j.at("samples")) g.samples.push_back(vec(v));
    c.field = std::move(g);
  } else {
    throw json::other_error::create(501, "unknown current type '" + type + "'", &j);
  }
  if (j.contains("variation")) {
    const json& v = j.at("variation");
    c.variation =
        world::TimeVariation{v.at("amplitude").get<double>(), v.at("period_s").get<double>(),
                             v.at("phase_rad").get<double>()};
  }
  return c;
}

}  // namespace

json world_to_json(const world::WorldSpec& w) {
  json j = {{"name", w.name},
            {"water", poly(w.water)},
            {"islands", obstacles(w.islands)},
            {"obstacles", obstacles(w.obstacles)},
            {"current", current_to_json(w.current)},
            {"wind",
             {{"mean_velocity_mps", vec(w.wind.mean_velocity_mps)},
              {"gust_stddev_mps", w.wind.gust_stddev_mps},
              {"gust_time_constant_s", w.wind.gust_time_constant_s}}},
            {"recharge_stations", points(w.recharge_stations)},
            {"assembly_points", points(w.assembly_points)},
            {"locations", points(w.locations)}};
  json areas = json::array();
  for (const auto& a : w.areas) {
    areas.push_back({{"name", a.name}, {"kind", a.kind}, {"polygon", poly(a.polygon)}});
  }
  j["areas"] = areas;
  if (w.base_station) {
    j["base_station"] = {{"name", w.base_station->name},
                         {"position", vec(w.base_station->position_m)},
                         {"radio_range_m", w.base_station->radio_range_m}};
  }
  return j;
}

world::WorldSpec world_from_json(const json& j) {
  world::WorldSpec w;
  w.name = j.at("name").get<std::string>();
  w.water = poly(j.at("water"));
  w.islands = obstacles(j.at("islands"));
  w.obstacles = obstacles(j.at("obstacles"));
  w.current = current_from_json(j.at("current"));
  const json& wind = j.at("wind");
  w.wind.mean_velocity_mps = vec(wind.at("mean_velocity_mps"));
  w.wind.gust_stddev_mps = wind.at("gust_stddev_mps").get<double>();
  w.wind.gust_time_constant_s = wind.at("gust_time_constant_s").get<double>();
  w.recharge_stations = points(j.at("recharge_stations"));
  w.assembly_points = points(j.at("assembly_points"));
  w.locations = points(j.at("locations"));
  for (const auto& a : j.at("areas")) {
    w.areas.push_back({a.at("name").get<std::string>(),
                       a.at("kind").get<std::string>(),
                       poly(a.at("polygon")),
                       {}});
  }
  if (j.contains("base_station")) {
    const json& b = j.at("base_station");
    w.base_station = world::BaseStation{b.at("name").get<std::string>(),
                                        vec(b.at("position")),
                                        b.at("radio_range_m").get<double>(),
                                        {}};
  }
  return w;
}

json header_to_json(const TraceHeader& h) {
  json boats = json::array();
  for (const auto& b : h.boats) {
    boats.push_back({{"name", b.name}, {"model", b.model_name}, {"model_path", b.model_path}});
  }
  return {{"type", "header"},
          {"format", kTraceFormatName},
          {"version", h.version},
          {"scenario", {{"name", h.scenario_name}, {"path", h.scenario_path}}},
          {"seed", h.seed},
          {"fidelity", h.fidelity == world::Fidelity::kFull ? "full" : "planar"},
          {"dt_s", h.dt_s},
          {"record_rate_hz", h.record_rate_hz},
          {"duration_s", h.duration_s},
          {"sample_fields", trace_sample_fields()},
          {"boats", boats},
          {"world", world_to_json(h.world)}};
}

TraceHeader header_from_json(const json& j) {
  TraceHeader h;
  h.version = j.at("version").get<int>();
  h.scenario_name = j.at("scenario").at("name").get<std::string>();
  h.scenario_path = j.at("scenario").at("path").get<std::string>();
  h.seed = j.at("seed").get<std::uint64_t>();
  h.fidelity = j.at("fidelity").get<std::string>() == "planar" ? world::Fidelity::kPlanar
                                                               : world::Fidelity::kFull;
  h.dt_s = j.at("dt_s").get<double>();
  h.record_rate_hz = j.at("record_rate_hz").get<double>();
  h.duration_s = j.at("duration_s").get<double>();
  for (const auto& b : j.at("boats")) {
    h.boats.push_back({b.at("name").get<std::string>(), b.at("model").get<std::string>(),
                       b.at("model_path").get<std::string>()});
  }
  h.world = world_from_json(j.at("world"));
  return h;
}

json boat_state_to_json(const TraceBoatState& s) {
  return json::array({s.x_m,           s.y_m,
                      s.z_m,           s.roll_rad,
                      s.pitch_rad,     s.yaw_rad,
                      s.vx_mps,        s.vy_mps,
                      s.vz_mps,        s.p_radps,
                      s.q_radps,       s.r_radps,
                      s.speed_mps,     s.thrust0_n,
                      s.thrust1_n,     s.fan0_rps,
                      s.fan1_rps,      s.vector_angle_rad,
                      s.battery_level, s.battery_fraction,
                      s.mode});
}

TraceBoatState boat_state_from_json(const json& j) {
  if (!j.is_array() || j.size() != trace_sample_fields().size()) {
    throw json::other_error::create(
        502, "a boat state must have " + std::to_string(trace_sample_fields().size()) + " fields",
        &j);
  }
  TraceBoatState s;
  double* fields[] = {&s.x_m,           &s.y_m,
                      &s.z_m,           &s.roll_rad,
                      &s.pitch_rad,     &s.yaw_rad,
                      &s.vx_mps,        &s.vy_mps,
                      &s.vz_mps,        &s.p_radps,
                      &s.q_radps,       &s.r_radps,
                      &s.speed_mps,     &s.thrust0_n,
                      &s.thrust1_n,     &s.fan0_rps,
                      &s.fan1_rps,      &s.vector_angle_rad,
                      &s.battery_level, &s.battery_fraction};
  for (std::size_t i = 0; i < std::size(fields); ++i) *fields[i] = j.at(i).get<double>();
  s.mode = j.at(20).get<int>();
  return s;
}

TraceSample sample_at(const Trace& trace, double time_s) {
  const auto& ss = trace.samples;
  if (ss.empty()) return {};
  if (time_s <= ss.front().time_s) return ss.front();
  if (time_s >= ss.back().time_s) return ss.back();
  const auto it = std::upper_bound(ss.begin(), ss.end(), time_s,
                                   [](double t, const TraceSample& s) { return t < s.time_s; });
  const TraceSample& b = *it;
  const TraceSample& a = *(it - 1);
  const double span = b.time_s - a.time_s;
  const double f = span > 0.0 ? (time_s - a.time_s) / span : 0.0;
  TraceSample out;
  out.time_s = time_s;
  out.tick = a.tick;
  const std::size_t n = std::min(a.boats.size(), b.boats.size());
  out.boats.resize(n);
  auto lerp = [f](double x, double y) { return x + f * (y - x); };
  auto alerp = [f](double x, double y) { return wrap_angle(x + f * wrap_angle(y - x)); };
  for (std::size_t i = 0; i < n; ++i) {
    const TraceBoatState& p = a.boats[i];
    const TraceBoatState& q = b.boats[i];
    TraceBoatState& r = out.boats[i];
    r = p;
    r.x_m = lerp(p.x_m, q.x_m);
    r.y_m = lerp(p.y_m, q.y_m);
    r.z_m = lerp(p.z_m, q.z_m);
    r.roll_rad = alerp(p.roll_rad, q.roll_rad);
    r.pitch_rad = alerp(p.pitch_rad, q.pitch_rad);
    r.yaw_rad = alerp(p.yaw_rad, q.yaw_rad);
    r.vx_mps = lerp(p.vx_mps, q.vx_mps);
    r.vy_mps = lerp(p.vy_mps, q.vy_mps);
    r.speed_mps = lerp(p.speed_mps, q.speed_mps);
    r.battery_level = lerp(p.battery_level, q.battery_level);
    r.battery_fraction = lerp(p.battery_fraction, q.battery_fraction);
  }
  return out;
}

namespace {

[[noreturn]] void bad_event(const json& j, const std::string& kind, const std::string& what) {
  throw json::other_error::create(504, "event '" + kind + "': " + what, &j);
}

int event_integer(const json& j, const std::string& kind, double v) {
  if (!(std::floor(v) == v) || std::abs(v) > 2147483647.0) {
    bad_event(j, kind, "value " + json(v).dump() + " is not an integer");
  }
  return static_cast<int>(v);
}

}  // namespace

json sim_event_to_json(const SimEvent& e, const std::string& boat_name) {
  json j = {{"type", "event"},
            {"tick", e.tick},
            {"t", e.time_s},
            {"boat", boat_name},
            {"kind", to_string(e.kind)}};
  std::string detail;
  double value = 0.0;
  std::visit(
      [&](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, CommandStarted>) {
          detail = to_string(p.command);
          value = static_cast<double>(p.waypoints);
        } else if constexpr (std::is_same_v<T, WaypointReached>) {
          value = static_cast<double>(p.index);
        } else if constexpr (std::is_same_v<T, PathEnded>) {
          value = static_cast<double>(p.waypoints);
        } else if constexpr (std::is_same_v<T, BatteryLevel>) {
          value = p.level;
        } else if constexpr (std::is_same_v<T, Contact>) {
          detail = p.other;
        } else if constexpr (std::is_same_v<T, Grounding>) {
          detail = p.shore;
          value = p.speed_mps;
        }
      },
      e.payload);
  if (!detail.empty()) j["detail"] = detail;
  if (value != 0.0) j["value"] = value;
  return j;
}

std::optional<SimEvent> sim_event_from_json(const json& j, const std::vector<TraceBoat>& boats) {
  const std::string name = j.at("kind").get<std::string>();
  const std::optional<SimEventKind> kind = sim_event_kind_from_string(name);
  if (!kind) return std::nullopt;  // a kind of a later writer: ignored (docs/trace-format.md)
  const std::string boat = j.at("boat").get<std::string>();
  int index = -1;
  for (std::size_t i = 0; i < boats.size(); ++i) {
    if (boats[i].name == boat) index = static_cast<int>(i);
  }
  if (index < 0 && !boat.empty()) bad_event(j, name, "unknown boat '" + boat + "'");
  const std::string detail = j.value("detail", std::string());
  const double value = j.value("value", 0.0);
  SimEventPayload payload;
  switch (*kind) {
    case SimEventKind::kCommand: {
      const std::optional<CommandKind> c = command_kind_from_string(detail);
      if (!c) bad_event(j, name, "unknown command '" + detail + "'");
      payload = CommandStarted{*c, event_integer(j, name, value)};
      break;
    }
    case SimEventKind::kWaypointReached:
      payload = WaypointReached{event_integer(j, name, value)};
      break;
    case SimEventKind::kPathCompleted:
    case SimEventKind::kGotoReached:
      payload = PathEnded{event_integer(j, name, value)};
      break;
    case SimEventKind::kStationEngaged:
    case SimEventKind::kStationReleased:
    case SimEventKind::kCapsized:
    case SimEventKind::kShoreBackOff:
      break;
    case SimEventKind::kBatteryLow:
    case SimEventKind::kBatteryCritical:
    case SimEventKind::kBatteryEmpty:
    case SimEventKind::kBatteryRecharged:
      payload = BatteryLevel{value};
      break;
    case SimEventKind::kCollisionBoat:
    case SimEventKind::kCollisionShore:
      payload = Contact{detail};
      break;
    case SimEventKind::kGrounded:
      payload = Grounding{detail, value};
      break;
  }
  return SimEvent(j.at("tick").get<std::int64_t>(), j.at("t").get<double>(), index, *kind,
                  std::move(payload));
}

}  // namespace flotilla::sim

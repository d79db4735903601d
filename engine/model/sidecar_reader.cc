// The YAML parameter sidecar of a boat model: strict keys with units in their names.
#include "engine/model/sidecar_reader.h"

#include <numbers>
#include <optional>

#include "engine/core/yaml_reader.h"

namespace flotilla::model {
namespace {

constexpr int kFormatVersion = 1;

enum class Range { kAny, kPositive, kNonNegative, kFraction, kPositiveFraction };

// Capacity of the energy model when capacity_wh is left out: a 4S 16 Ah pack.
constexpr double kDefaultEnergyCapacityWh = 237.0;

std::string format_number(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// Reads `key` into `out` when present and checks its range; `out` keeps its value otherwise.
void read_number(MapReader& r, const std::string& key, double& out, Range range = Range::kAny) {
  const YamlValue v = r.get(key);
  if (!v.defined()) return;
  const std::string what = r.what() + "." + key;
  const std::optional<double> x = v.as_double(r.sink(), what);
  if (!x) return;
  const char* rule = nullptr;
  if (range == Range::kPositive && !(*x > 0.0)) rule = "must be > 0";
  if (range == Range::kNonNegative && !(*x >= 0.0)) rule = "must be >= 0";
  if (range == Range::kFraction && !(*x >= 0.0 && *x <= 1.0)) rule = "must be in [0, 1]";
  if (range == Range::kPositiveFraction && !(*x > 0.0 && *x <= 1.0)) rule = "must be in (0, 1]";
  if (rule != nullptr) {
    r.sink().error(v.where(), what + " " + rule + ", got " + format_number(*x));
    return;
  }
  out = *x;
}

void read_count(MapReader& r, const std::string& key, int& out, int min_value, int max_value) {
  const YamlValue v = r.get(key);
  if (!v.defined()) return;
  const std::string what = r.what() + "." + key;
  const std::optional<long long> x = v.as_int(r.sink(), what);
  if (!x) return;
  if (*x < min_value || *x > max_value) {
    r.sink().error(v.where(), what + " must be between " + std::to_string(min_value) + " and " +
                                  std::to_string(max_value) + ", got " + std::to_string(*x));
    return;
  }
  out = static_cast<int>(*x);
}

void read_bool(MapReader& r, const std::string& key, bool& out) {
  out = r.optional_bool(key, out);
}

// A string key that must be one of `choices`; returns the index of the choice, or nullopt.
std::optional<std::size_t> read_choice(MapReader& r, const std::string& key,
                                       const std::vector<std::string>& choices) {
  const YamlValue v = r.get(key);
  if (!v.defined()) return std::nullopt;
  const std::string what = r.what() + "." + key;
  const std::optional<std::string> s = v.as_string(r.sink(), what);
  if (!s) return std::nullopt;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (*s == choices[i]) return i;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  const std::string guess = closest_match(*s, choices);
  r.sink().error(v.where(), what + " must be one of " + list + ", got '" + *s + "'",
                 guess.empty() ? std::string() : "did you mean '" + guess + "'?");
  return std::nullopt;
}

void read_hull(const YamlValue& v, Hull& h, DiagnosticSink& sink) {
  MapReader r(v, sink, "hull");
  read_number(r, "length_m", h.length_m, Range::kPositive);
  read_number(r, "beam_m", h.beam_m, Range::kPositive);
  read_number(r, "height_m", h.height_m, Range::kPositive);
  read_number(r, "bottom_z_m", h.bottom_z_m);
  read_count(r, "columns_x", h.columns_x, 1, 64);
  read_count(r, "columns_y", h.columns_y, 1, 64);
  r.finish();
}

void read_hydrodynamics(const YamlValue& v, Hydrodynamics& h, DiagnosticSink& sink) {
  MapReader r(v, sink, "hydrodynamics");
  read_number(r, "water_density_kgpm3", h.water_density_kgpm3, Range::kPositive);
  read_number(r, "x_u_kgps", h.x_u, Range::kNonNegative);
  read_number(r, "x_uu_kgpm", h.x_uu, Range::kNonNegative);
  read_number(r, "y_v_kgps", h.y_v, Range::kNonNegative);
  read_number(r, "z_w_kgps", h.z_w, Range::kNonNegative);
  read_number(r, "k_p_nms", h.k_p, Range::kNonNegative);
  read_number(r, "m_q_nms", h.m_q, Range::kNonNegative);
  read_number(r, "n_r_nms", h.n_r, Range::kNonNegative);
  read_number(r, "n_rr_nms2", h.n_rr, Range::kNonNegative);
  read_number(r, "crossflow_cd", h.crossflow_cd, Range::kNonNegative);
  read_count(r, "crossflow_strips", h.crossflow_strips, 1, 1000);
  read_bool(r, "added_mass", h.added_mass);
  read_number(r, "added_mass_k_x", h.k_x, Range::kPositiveFraction);
  read_number(r, "added_mass_k_y", h.k_y, Range::kPositiveFraction);
  read_number(r, "added_mass_k_yaw", h.k_yaw, Range::kPositiveFraction);
  r.finish();
}

void read_fan(const YamlValue& v, const std::string& what, Fan& f, DiagnosticSink& sink) {
  MapReader r(v, sink, what);
  f.name = r.optional_string("name", f.name);
  const YamlValue pos = r.get("position_m");
  if (pos.defined()) {
    if (auto p = pos.as_vector(sink, what + ".position_m", 3))
      f.position_m = {(*p)[0], (*p)[1], (*p)[2]};
  }
  read_number(r, "diameter_m", f.diameter_m, Range::kPositive);
  read_number(r, "thrust_coeff", f.thrust_coeff, Range::kNonNegative);
  read_number(r, "power_coeff", f.power_coeff, Range::kNonNegative);
  read_number(r, "max_speed_rps", f.max_speed_rps, Range::kPositive);
  read_number(r, "motor_tau_s", f.motor_tau_s, Range::kPositive);
  read_number(r, "advance_ratio_zero", f.advance_ratio_zero, Range::kPositive);
  read_number(r, "air_density_kgpm3", f.air_density_kgpm3, Range::kPositive);
  const YamlValue spin = r.get("spin_direction");
  if (spin.defined()) {
    if (auto s = spin.as_int(sink, what + ".spin_direction")) {
      if (*s == 1 || *s == -1) {
        f.spin_direction = static_cast<int>(*s);
      } else {
        sink.error(spin.where(),
                   what + ".spin_direction must be 1 or -1, got " + std::to_string(*s));
      }
    }
  }
  read_number(r, "electrical_efficiency", f.electrical_efficiency, Range::kPositiveFraction);
  r.finish();
}

void read_actuators(const YamlValue& v, Actuators& a, DiagnosticSink& sink) {
  MapReader r(v, sink, "actuators");
  if (auto layout = read_choice(r, "layout", {"vectored", "differential"})) {
    a.layout = *layout == 0 ? ActuatorLayout::kVectored : ActuatorLayout::kDifferential;
  }
  double max_angle_deg = a.max_vector_angle_rad * 180.0 / std::numbers::pi;
  const YamlValue angle = r.get("max_vector_angle_deg");
  read_number(r, "max_vector_angle_deg", max_angle_deg, Range::kNonNegative);
  if (angle.defined() && max_angle_deg >= 90.0) {
    sink.error(angle.where(),
               "actuators.max_vector_angle_deg must be < 90, got " + format_number(max_angle_deg));
  } else {
    a.max_vector_angle_rad = max_angle_deg * std::numbers::pi / 180.0;
  }
  read_number(r, "vector_rate_radps", a.vector_rate_radps, Range::kPositive);
  const YamlValue fans = r.get("fans");
  r.finish();

  const bool differential = a.layout == ActuatorLayout::kDifferential;
  const std::size_t wanted = differential ? 2 : 1;
  if (fans.defined()) {
    const std::vector<YamlValue> items = fans.elements(sink, "actuators.fans");
    if (!fans.is_sequence()) return;
    if (items.size() != wanted) {
      sink.error(fans.where(),
                 std::string("a ") + (differential ? "differential" : "vectored") +
                     " layout needs exactly " + std::to_string(wanted) + " fan" +
                     (wanted == 1 ? "" : "s") + ", got " + std::to_string(items.size()),
                 differential ? "list the left fan first, then the right fan"
                              : "use layout: differential for two fixed fans");
      return;
    }
    a.fans.assign(wanted, Fan{});
    for (std::size_t i = 0; i < items.size(); ++i) {
      a.fans[i].name = differential ? (i == 0 ? "left" : "right") : "fan";
      read_fan(items[i], "actuators.fans[" + std::to_string(i) + "]", a.fans[i], sink);
    }
    return;
  }
  if (a.fans.size() != wanted) {
    sink.error(v.where(),
               std::string("a ") + (differential ? "differential" : "vectored") +
                   " layout needs exactly " + std::to_string(wanted) + " fan" +
                   (wanted == 1 ? "" : "s") + ", got none",
               "add actuators.fans");
  }
}

void read_wind(const YamlValue& v, WindDrag& w, DiagnosticSink& sink) {
  MapReader r(v, sink, "wind_drag");
  read_number(r, "c_x_kgpm", w.c_x, Range::kNonNegative);
  read_number(r, "c_y_kgpm", w.c_y, Range::kNonNegative);
  read_number(r, "c_n_kg", w.c_n, Range::kNonNegative);
  r.finish();
}

// Keys of one battery model that the other model does not accept.
void reject_keys(MapReader& r, const std::vector<std::string>& keys, const std::string& model,
                 const std::string& other) {
  for (const auto& key : keys) {
    const YamlValue k = r.get(key);
    if (!k.defined()) continue;
    r.sink().error(k.where(), "battery." + key + " belongs to the " + other +
                                  " battery model, but battery.model is " + model);
  }
}

void read_battery(const YamlValue& v, BatteryParams& b, DiagnosticSink& sink) {
  MapReader r(v, sink, "battery");
  if (auto kind = read_choice(r, "model", {"distance", "energy"})) {
    b.kind = *kind == 0 ? BatteryModelKind::kDistance : BatteryModelKind::kEnergy;
  }
  if (b.kind == BatteryModelKind::kDistance) {
    read_number(r, "capacity_units", b.capacity, Range::kPositive);
    read_number(r, "units_per_m", b.units_per_m, Range::kNonNegative);
    read_number(r, "interval_s", b.interval_s, Range::kPositive);
    read_number(r, "noise", b.noise, Range::kFraction);
    reject_keys(r, {"capacity_wh", "hotel_load_w"}, "distance", "energy");
  } else {
    b.capacity = kDefaultEnergyCapacityWh;
    read_number(r, "capacity_wh", b.capacity, Range::kPositive);
    read_number(r, "hotel_load_w", b.hotel_load_w, Range::kNonNegative);
    reject_keys(r, {"capacity_units", "units_per_m", "interval_s", "noise"}, "energy", "distance");
  }
  const YamlValue critical = r.get("critical_fraction");
  read_number(r, "low_fraction", b.low_fraction, Range::kFraction);
  read_number(r, "critical_fraction", b.critical_fraction, Range::kFraction);
  r.finish();
  if (b.critical_fraction > b.low_fraction) {
    sink.error(critical.defined() ? critical.where() : v.where(),
               "battery.critical_fraction (" + format_number(b.critical_fraction) +
                   ") must not exceed battery.low_fraction (" + format_number(b.low_fraction) +
                   ")");
  }
}

void read_control(const YamlValue& v, ControlParams& c, DiagnosticSink& sink) {
  MapReader r(v, sink, "control");
  read_number(r, "cruise_speed_mps", c.cruise_speed_mps, Range::kPositive);
  read_number(r, "acceptance_radius_m", c.acceptance_radius_m, Range::kPositive);
  read_number(r, "lookahead_m", c.lookahead_m, Range::kPositive);
  read_number(r, "heading_kp_per_rad", c.heading_kp, Range::kNonNegative);
  read_number(r, "heading_kd_s", c.heading_kd, Range::kNonNegative);
  read_number(r, "speed_kp_s_per_m", c.speed_kp, Range::kNonNegative);
  read_number(r, "station_radius_m", c.station_radius_m, Range::kPositive);
  read_number(r, "station_hysteresis_m", c.station_hysteresis_m, Range::kNonNegative);
  r.finish();
  if (c.station_hysteresis_m >= c.station_radius_m) {
    sink.error(v.where(), "control.station_hysteresis_m (" + format_number(c.station_hysteresis_m) +
                              ") must be smaller than control.station_radius_m (" +
                              format_number(c.station_radius_m) + ")");
  }
}

}  // namespace

void read_sidecar(const std::string& text, const std::string& path, BoatModel& model,
                  DiagnosticSink& sink) {
  YamlValue root;
  try {
    root = load_yaml_text(text, path);
  } catch (const LoadError& e) {
    for (const auto& d : e.diagnostics()) sink.add(d);
    return;
  }
  if (root.is_null() || !root.defined()) return;  // an empty sidecar keeps every default
  MapReader r(root, sink, "boat parameters");
  if (!r.ok()) return;
  const YamlValue version = r.get("format_version");
  if (version.defined()) {
    auto n = version.as_int(sink, "format_version");
    if (n && *n != kFormatVersion) {
      sink.error(version.where(), "unsupported format_version " + std::to_string(*n),
                 "this Flotilla reads format_version " + std::to_string(kFormatVersion));
    }
  }
  if (auto v = r.get("hull"); v.defined()) read_hull(v, model.hull, sink);
  if (auto v = r.get("hydrodynamics"); v.defined()) read_hydrodynamics(v, model.hydro, sink);
  if (auto v = r.get("actuators"); v.defined()) read_actuators(v, model.actuators, sink);
  if (auto v = r.get("wind_drag"); v.defined()) read_wind(v, model.wind, sink);
  if (auto v = r.get("battery"); v.defined()) read_battery(v, model.battery, sink);
  if (auto v = r.get("control"); v.defined()) read_control(v, model.control, sink);
  r.finish();
}

}  // namespace flotilla::model

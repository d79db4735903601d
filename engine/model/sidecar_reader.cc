// The YAML parameter sidecar of a boat model: strict keys with units in their names.
#include "engine/model/sidecar_reader.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "engine/core/yaml_reader.h"

namespace flotilla::model {
namespace {

constexpr int kFormatVersion = 1;

// The accepted ranges of the sidecar's numbers (messages: "must be > 0", "must be in [0, 1]").
const Bounds kAny{};
const Bounds kPositive = Bounds::positive();
const Bounds kNonNegative = Bounds::non_negative();
const Bounds kFraction = Bounds::in(0.0, 1.0);
const Bounds kPositiveFraction{0.0, 1.0, true, false, true, {}, {}};
// Times (motor lag, battery update interval): > 0 and at most 10^7 s, the longest run.
const Bounds kTime = Bounds::positive(1e7).hint_above("runs are at most 1e+07 s long");
// Rates of the actuators (fan rev/s, vectoring rad/s): > 0 and at most 10^4, far above any fan.
const Bounds kRate = Bounds::positive(1e4).hint_above("a sanity bound: no fan turns that fast");

// Capacity of the energy model when capacity_wh is left out: a 4S 16 Ah pack.
constexpr double kDefaultEnergyCapacityWh = 237.0;

// Reads `key` into `out` when present and in `bounds`; `out` keeps its value otherwise.
void read_number(MapReader& r, const std::string& key, double& out, const Bounds& bounds = kAny) {
  out = r.optional_double(key, bounds, out);
}

void read_count(MapReader& r, const std::string& key, int& out, int min_value, int max_value) {
  out = static_cast<int>(r.optional_int(key, Bounds::in(min_value, max_value), out));
}

void read_bool(MapReader& r, const std::string& key, bool& out) {
  out = r.optional_bool(key, out);
}

void read_hull(const YamlValue& v, Hull& h, DiagnosticSink& sink) {
  MapReader r(v, sink, "hull");
  read_number(r, "length_m", h.length_m, kPositive);
  double capsize_deg = h.capsize_angle_rad * 180.0 / std::numbers::pi;
  read_number(r, "capsize_angle_deg", capsize_deg, Bounds::positive(180.0));
  h.capsize_angle_rad = capsize_deg * std::numbers::pi / 180.0;
  if (r.has("aground_speed_mps")) {
    // Above 50 m/s the physics counts a state as exploded (WaterWorldOptions::max_speed_mps), so a
    // higher limit could never be reached.
    const double limit = r.optional_double(
        "aground_speed_mps",
        Bounds::positive(50.0).hint_above("boats faster than 50 m/s stop the run as exploded"),
        std::numeric_limits<double>::quiet_NaN());
    if (std::isfinite(limit)) h.aground_speed_mps = limit;
  }
  read_number(r, "beam_m", h.beam_m, kPositive);
  read_number(r, "height_m", h.height_m, kPositive);
  read_number(r, "bottom_z_m", h.bottom_z_m);
  read_count(r, "columns_x", h.columns_x, 1, 64);
  read_count(r, "columns_y", h.columns_y, 1, 64);
  r.finish();
}

void read_hydrodynamics(const YamlValue& v, Hydrodynamics& h, DiagnosticSink& sink) {
  MapReader r(v, sink, "hydrodynamics");
  read_number(r, "water_density_kgpm3", h.water_density_kgpm3, kPositive);
  read_number(r, "x_u_kgps", h.x_u, kNonNegative);
  read_number(r, "x_uu_kgpm", h.x_uu, kNonNegative);
  read_number(r, "y_v_kgps", h.y_v, kNonNegative);
  read_number(r, "z_w_kgps", h.z_w, kNonNegative);
  read_number(r, "k_p_nms", h.k_p, kNonNegative);
  read_number(r, "m_q_nms", h.m_q, kNonNegative);
  read_number(r, "n_r_nms", h.n_r, kNonNegative);
  read_number(r, "n_rr_nms2", h.n_rr, kNonNegative);
  read_number(r, "crossflow_cd", h.crossflow_cd, kNonNegative);
  read_count(r, "crossflow_strips", h.crossflow_strips, 1, 1000);
  read_bool(r, "added_mass", h.added_mass);
  read_bool(r, "added_mass_coriolis", h.added_mass_coriolis);
  read_number(r, "added_mass_k_x", h.k_x, kPositiveFraction);
  read_number(r, "added_mass_k_y", h.k_y, kPositiveFraction);
  read_number(r, "added_mass_k_yaw", h.k_yaw, kPositiveFraction);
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
  read_number(r, "diameter_m", f.diameter_m, kPositive);
  read_number(r, "thrust_coeff", f.thrust_coeff, kNonNegative);
  read_number(r, "power_coeff", f.power_coeff, kNonNegative);
  read_number(r, "max_speed_rps", f.max_speed_rps, kRate);
  read_number(r, "motor_tau_s", f.motor_tau_s, kTime);
  read_number(r, "advance_ratio_zero", f.advance_ratio_zero, kPositive);
  read_number(r, "air_density_kgpm3", f.air_density_kgpm3, kPositive);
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
  read_number(r, "electrical_efficiency", f.electrical_efficiency, kPositiveFraction);
  r.finish();
}

void read_actuators(const YamlValue& v, Actuators& a, DiagnosticSink& sink) {
  MapReader r(v, sink, "actuators");
  a.layout = r.optional_choice<ActuatorLayout>("layout", "layout",
                                               {{"vectored", ActuatorLayout::kVectored},
                                                {"differential", ActuatorLayout::kDifferential}})
                 .value_or(a.layout);
  double max_angle_deg = a.max_vector_angle_rad * 180.0 / std::numbers::pi;
  read_number(r, "max_vector_angle_deg", max_angle_deg,
              Bounds{0.0, 90.0, false, true, false, {}, {}});
  a.max_vector_angle_rad = max_angle_deg * std::numbers::pi / 180.0;
  read_number(r, "vector_rate_radps", a.vector_rate_radps, kRate);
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
  read_number(r, "c_x_kgpm", w.c_x, kNonNegative);
  read_number(r, "c_y_kgpm", w.c_y, kNonNegative);
  read_number(r, "c_n_kg", w.c_n, kNonNegative);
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
  b.kind = r.optional_choice<BatteryModelKind>(
                "model", "battery model",
                {{"distance", BatteryModelKind::kDistance}, {"energy", BatteryModelKind::kEnergy}})
               .value_or(b.kind);
  if (b.kind == BatteryModelKind::kDistance) {
    read_number(r, "capacity_units", b.capacity, kPositive);
    read_number(r, "units_per_m", b.units_per_m, kNonNegative);
    read_number(r, "interval_s", b.interval_s, kTime);
    read_number(r, "noise", b.noise, kFraction);
    reject_keys(r, {"capacity_wh", "hotel_load_w"}, "distance", "energy");
  } else {
    b.capacity = kDefaultEnergyCapacityWh;
    read_number(r, "capacity_wh", b.capacity, kPositive);
    read_number(r, "hotel_load_w", b.hotel_load_w, kNonNegative);
    reject_keys(r, {"capacity_units", "units_per_m", "interval_s", "noise"}, "energy", "distance");
  }
  const YamlValue critical = r.get("critical_fraction");
  read_number(r, "low_fraction", b.low_fraction, kFraction);
  read_number(r, "critical_fraction", b.critical_fraction, kFraction);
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
  read_number(r, "cruise_speed_mps", c.cruise_speed_mps, kPositive);
  read_number(r, "acceptance_radius_m", c.acceptance_radius_m, kPositive);
  c.guidance = r.optional_choice<Guidance>("guidance", "guidance",
                                           {{"velocity_vector", Guidance::kVelocityVector},
                                            {"pivot_turns", Guidance::kPivotTurns}})
                   .value_or(c.guidance);
  read_number(r, "lookahead_m", c.lookahead_m, kPositive);
  read_number(r, "los_lookahead_m", c.los_lookahead_m, kPositive);
  read_number(r, "heading_kp_per_rad", c.heading_kp, kNonNegative);
  read_number(r, "heading_kd_s", c.heading_kd, kNonNegative);
  read_number(r, "speed_kp_s_per_m", c.speed_kp, kNonNegative);
  read_number(r, "station_radius_m", c.station_radius_m, kPositive);
  read_number(r, "station_hysteresis_m", c.station_hysteresis_m, kNonNegative);
  read_bool(r, "avoidance", c.avoidance);
  read_number(r, "avoidance_margin_m", c.avoidance_margin_m, kNonNegative);
  read_number(r, "avoidance_time_horizon_s", c.avoidance_time_horizon_s, kPositive);
  read_bool(r, "shore_back_off", c.shore_back_off);
  read_bool(r, "contact_brake", c.contact_brake);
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

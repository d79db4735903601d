// The YAML parameter sidecar: values, defaults, and every error with its exact text and location.
#include <gtest/gtest.h>

#include <numbers>

#include "engine/model/sidecar_reader.h"

namespace flotilla::model {
namespace {

const std::string kPath = "models/boat/boat.yaml";

// All diagnostics of reading `text`, one per line, or "ok".
std::string errors(const std::string& text, BoatModel* out = nullptr) {
  BoatModel m = default_boat_model();
  DiagnosticSink sink;
  read_sidecar(text, kPath, m, sink);
  if (out != nullptr) *out = m;
  if (sink.diagnostics().empty()) return "ok";
  return LoadError(sink.diagnostics()).what();
}

TEST(Sidecar, EmptyKeepsDefaults) {
  BoatModel m;
  EXPECT_EQ(errors("", &m), "ok");
  EXPECT_DOUBLE_EQ(m.hydro.x_u, 5.0);
  ASSERT_EQ(m.actuators.fans.size(), 1u);
}

TEST(Sidecar, ValuesAndUnits) {
  BoatModel m;
  EXPECT_EQ(errors("actuators:\n"
                   "  max_vector_angle_deg: 30\n"
                   "  fans:\n"
                   "    - position_m: [-0.5, 0, 0.3]\n"
                   "      spin_direction: -1\n"
                   "hydrodynamics:\n"
                   "  added_mass: false\n"
                   "  n_rr_nms2: 12.5\n"
                   "battery:\n"
                   "  model: energy\n",
                   &m),
            "ok");
  EXPECT_DOUBLE_EQ(m.actuators.max_vector_angle_rad, std::numbers::pi / 6.0);
  EXPECT_EQ(m.actuators.fans[0].name, "fan");
  EXPECT_EQ(m.actuators.fans[0].position_m, Eigen::Vector3d(-0.5, 0, 0.3));
  EXPECT_EQ(m.actuators.fans[0].spin_direction, -1);
  EXPECT_FALSE(m.hydro.added_mass);
  EXPECT_DOUBLE_EQ(m.hydro.n_rr, 12.5);
  EXPECT_EQ(m.battery.kind, BatteryModelKind::kEnergy);
  EXPECT_DOUBLE_EQ(m.battery.capacity, 237.0);  // the energy model's default pack
}

TEST(Sidecar, UnknownParameter) {
  EXPECT_EQ(errors("hydrodynamics:\n  x_u_kgsp: 5.0\n"),
            "models/boat/boat.yaml:2:3: error: unknown key 'x_u_kgsp' in hydrodynamics\n"
            "  hint: did you mean 'x_u_kgps'?");
}

TEST(Sidecar, UnknownSection) {
  EXPECT_EQ(errors("format_version: 1\nhydrodynamic:\n  x_u_kgps: 5.0\n"),
            "models/boat/boat.yaml:2:1: error: unknown key 'hydrodynamic' in boat parameters\n"
            "  hint: did you mean 'hydrodynamics'?");
}

TEST(Sidecar, WrongTypes) {
  EXPECT_EQ(errors("hull:\n  columns_x: six\n"),
            "models/boat/boat.yaml:2:14: error: hull.columns_x must be an integer, got 'six'");
  EXPECT_EQ(errors("hydrodynamics:\n  x_u_kgps: fast\n"),
            "models/boat/boat.yaml:2:13: error: hydrodynamics.x_u_kgps must be a number, got "
            "'fast'");
  EXPECT_EQ(errors("hydrodynamics:\n  added_mass: 1.5\n"),
            "models/boat/boat.yaml:2:15: error: hydrodynamics.added_mass must be true or false, "
            "got '1.5'");
  EXPECT_EQ(errors("hull: 3\n"),
            "models/boat/boat.yaml:1:7: error: hull must be a mapping (key: value), got '3'");
  EXPECT_EQ(errors("actuators:\n  fans:\n    - position_m: [1, 2]\n"),
            "models/boat/boat.yaml:3:19: error: actuators.fans[0].position_m must be a list of 3 "
            "numbers, got a list of 2");
  EXPECT_EQ(errors("actuators:\n  fans: none\n"),
            "models/boat/boat.yaml:2:9: error: actuators.fans must be a list, got 'none'");
}

TEST(Sidecar, OutOfRange) {
  EXPECT_EQ(
      errors("actuators:\n  fans:\n    - diameter_m: -0.3\n"),
      "models/boat/boat.yaml:3:19: error: actuators.fans[0].diameter_m must be > 0, got -0.3");
  EXPECT_EQ(errors("hydrodynamics:\n  y_v_kgps: -2\n"),
            "models/boat/boat.yaml:2:13: error: hydrodynamics.y_v_kgps must be >= 0, got -2");
  EXPECT_EQ(errors("hydrodynamics:\n  added_mass_k_y: 0\n"),
            "models/boat/boat.yaml:2:19: error: hydrodynamics.added_mass_k_y must be in (0, 1], "
            "got 0");
  EXPECT_EQ(errors("battery:\n  noise: 1.5\n"),
            "models/boat/boat.yaml:2:10: error: battery.noise must be in [0, 1], got 1.5");
  EXPECT_EQ(errors("hull:\n  columns_y: 0\n"),
            "models/boat/boat.yaml:2:14: error: hull.columns_y must be between 1 and 64, got 0");
  EXPECT_EQ(
      errors("actuators:\n  max_vector_angle_deg: 95\n"),
      "models/boat/boat.yaml:2:25: error: actuators.max_vector_angle_deg must be < 90, got 95");
  EXPECT_EQ(errors("actuators:\n  fans:\n    - spin_direction: 0\n"),
            "models/boat/boat.yaml:3:23: error: actuators.fans[0].spin_direction must be 1 or -1, "
            "got 0");
}

TEST(Sidecar, AgroundSpeedIsOffByDefaultAndChecked) {
  BoatModel m;
  EXPECT_EQ(errors("", &m), "ok");
  EXPECT_FALSE(m.hull.aground_speed_mps.has_value()) << "no groundings unless a model asks";
  EXPECT_EQ(errors("hull:\n  aground_speed_mps: 1.5\n", &m), "ok");
  EXPECT_EQ(m.hull.aground_speed_mps, 1.5);
  EXPECT_EQ(errors("hull:\n  aground_speed_mps: 0\n", &m),
            "models/boat/boat.yaml:2:22: error: hull.aground_speed_mps must be > 0, got 0");
  EXPECT_FALSE(m.hull.aground_speed_mps.has_value());
  EXPECT_EQ(errors("hull:\n  aground_speed_mps: 60\n"),
            "models/boat/boat.yaml:2:22: error: hull.aground_speed_mps must be <= 50, got 60\n"
            "  hint: boats faster than 50 m/s stop the run as exploded");
  EXPECT_EQ(errors("hull:\n  aground_speed_mps: fast\n"),
            "models/boat/boat.yaml:2:22: error: hull.aground_speed_mps must be a number, got "
            "'fast'");
}

TEST(Sidecar, DifferentialLayoutNeedsTwoFans) {
  EXPECT_EQ(errors("actuators:\n"
                   "  layout: differential\n"
                   "  fans:\n"
                   "    - name: only\n"),
            "models/boat/boat.yaml:4:5: error: a differential layout needs exactly 2 fans, got 1\n"
            "  hint: list the left fan first, then the right fan");
  EXPECT_EQ(
      errors("actuators:\n  layout: differential\n"),
      "models/boat/boat.yaml:2:3: error: a differential layout needs exactly 2 fans, got none\n"
      "  hint: add actuators.fans");
}

TEST(Sidecar, VectoredLayoutNeedsOneFan) {
  EXPECT_EQ(errors("actuators:\n"
                   "  fans:\n"
                   "    - name: a\n"
                   "    - name: b\n"),
            "models/boat/boat.yaml:3:5: error: a vectored layout needs exactly 1 fan, got 2\n"
            "  hint: use layout: differential for two fixed fans");
}

TEST(Sidecar, DifferentialFansAreNamedLeftAndRight) {
  BoatModel m;
  EXPECT_EQ(errors("actuators:\n  layout: differential\n  fans:\n    - {}\n    - {}\n", &m), "ok");
  ASSERT_EQ(m.actuators.fans.size(), 2u);
  EXPECT_EQ(m.actuators.fans[0].name, "left");
  EXPECT_EQ(m.actuators.fans[1].name, "right");
}

TEST(Sidecar, UnknownLayout) {
  EXPECT_EQ(errors("actuators:\n  layout: diferential\n"),
            "models/boat/boat.yaml:2:11: error: actuators.layout: unknown layout 'diferential'\n"
            "  hint: did you mean 'differential'?");
}

TEST(Sidecar, GuidanceIsAChoice) {
  BoatModel m;
  EXPECT_EQ(errors("control:\n  guidance: pivot_turns\n  los_lookahead_m: 6\n", &m), "ok");
  EXPECT_EQ(m.control.guidance, Guidance::kPivotTurns);
  EXPECT_DOUBLE_EQ(m.control.los_lookahead_m, 6.0);
  EXPECT_EQ(errors("control:\n  guidance: pivot\n"),
            "models/boat/boat.yaml:2:13: error: control.guidance: unknown guidance 'pivot'\n"
            "  hint: one of: velocity_vector, pivot_turns");
  EXPECT_EQ(errors("control:\n  los_lookahead_m: 0\n"),
            "models/boat/boat.yaml:2:20: error: control.los_lookahead_m must be > 0, got 0");
}

TEST(Sidecar, ControlSwitchesAreBools) {
  // Each is on by default, reads false, and any other value is an error at the value.
  struct Switch {
    std::string key;
    bool ControlParams::*field;
    std::string at;  // line:column of the value
  };
  for (const Switch& sw : {Switch{"shore_back_off", &ControlParams::shore_back_off, "2:19"},
                           Switch{"contact_brake", &ControlParams::contact_brake, "2:18"}}) {
    BoatModel m;
    EXPECT_TRUE(m.control.*sw.field) << sw.key;
    EXPECT_EQ(errors("control:\n  " + sw.key + ": false\n", &m), "ok");
    EXPECT_FALSE(m.control.*sw.field) << sw.key;
    EXPECT_EQ(errors("control:\n  " + sw.key + ": sometimes\n"),
              "models/boat/boat.yaml:" + sw.at + ": error: control." + sw.key +
                  " must be true or false, got 'sometimes'");
  }
}

TEST(Sidecar, TimesRatesAndChoicesAreChecked) {
  EXPECT_EQ(errors("battery:\n  interval_s: 1e300\n"),
            "models/boat/boat.yaml:2:15: error: battery.interval_s must be <= 1e+07, got 1e+300\n"
            "  hint: runs are at most 1e+07 s long");
  EXPECT_EQ(errors("actuators:\n  vector_rate_radps: 1e300\n"),
            "models/boat/boat.yaml:2:22: error: actuators.vector_rate_radps must be <= 10000, got "
            "1e+300\n"
            "  hint: a sanity bound: no fan turns that fast");
  EXPECT_EQ(errors("battery:\n  model: fusion\n"),
            "models/boat/boat.yaml:2:10: error: battery.model: unknown battery model 'fusion'\n"
            "  hint: one of: distance, energy");
}

TEST(Sidecar, BatteryKeysOfTheOtherModel) {
  EXPECT_EQ(
      errors("battery:\n  model: energy\n  units_per_m: 0.1\n"),
      "models/boat/boat.yaml:3:16: error: battery.units_per_m belongs to the distance battery "
      "model, but battery.model is energy");
  EXPECT_EQ(errors("battery:\n  capacity_wh: 100\n"),
            "models/boat/boat.yaml:2:16: error: battery.capacity_wh belongs to the energy battery "
            "model, but battery.model is distance");
}

TEST(Sidecar, BatteryThresholdsOrdered) {
  EXPECT_EQ(errors("battery:\n  low_fraction: 0.2\n  critical_fraction: 0.25\n"),
            "models/boat/boat.yaml:3:22: error: battery.critical_fraction (0.25) must not exceed "
            "battery.low_fraction (0.2)");
}

TEST(Sidecar, StationHysteresisBelowRadius) {
  EXPECT_EQ(
      errors("control:\n  station_radius_m: 2\n  station_hysteresis_m: 2\n"),
      "models/boat/boat.yaml:2:3: error: control.station_hysteresis_m (2) must be smaller than "
      "control.station_radius_m (2)");
}

TEST(Sidecar, FormatVersion) {
  EXPECT_EQ(errors("format_version: 2\n"),
            "models/boat/boat.yaml:1:17: error: unsupported format_version 2\n"
            "  hint: this Flotilla reads format_version 1");
}

TEST(Sidecar, YamlSyntaxError) {
  EXPECT_EQ(errors("hull:\n  length_m: [1.0\n"),
            "models/boat/boat.yaml:3:1: error: invalid YAML: end of sequence flow not found");
}

TEST(Sidecar, NotAMapping) {
  EXPECT_EQ(errors("- 1\n- 2\n"),
            "models/boat/boat.yaml:1:1: error: boat parameters must be a mapping (key: value), got "
            "a list");
}

}  // namespace
}  // namespace flotilla::model

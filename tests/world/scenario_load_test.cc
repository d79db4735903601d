// A scenario with every section and key: each value lands in the right field of the spec.
#include <gtest/gtest.h>

#include <numbers>

#include "engine/world/scenario_loader.h"
#include "tests/world/scenario_test_util.h"

namespace flotilla::world {
namespace {

using testing::TempDir;

constexpr const char* kFull = R"(format: flotilla-scenario/1
name: everything
description: every key of the format
world:
  name: pond
  water: [[0, 0], [200, 0], [200, 100], [0, 100]]
  islands:
    - name: rock
      polygon: [[90, 40], [110, 40], [110, 60], [90, 60]]
    - [[20, 20], [30, 20], [25, 28]]
  obstacles:
    - {name: pier, polygon: [[150, 0], [152, 0], [152, 10], [150, 10]]}
  current:
    type: uniform
    velocity_mps: [0.1, -0.05]
    variation: {amplitude: 0.5, period_s: 120, phase_deg: 90}
  wind: {velocity_mps: [3, 1], gust_stddev_mps: 0.5, gust_time_constant_s: 8}
  recharge_stations:
    - {name: dock, position: [10, 90]}
  assembly_points:
    - {name: meet, position: [60, 80]}
  base_station: {name: hq, position: [0, 50], radio_range_m: 150}
  areas:
    - name: rapids
      kind: dangerous
      polygon: [[160, 60], [190, 60], [190, 90], [160, 90]]
  locations:
    - [40, 40]
    - {name: deep, position: [130, 30]}
    - [170, 20]
boats:
  - {name: alpha, model: boat.urdf, position: [50, 50], yaw_deg: 90, battery_fraction: 0.75}
  - {name: bravo, model: models/b.urdf, position: [60, 10], yaw_rad: -1.5}
sim:
  fidelity: planar
  dt_s: 1/50
  seed: 42
  duration_s: 120
  control_rate_hz: 10
  record_rate_hz: 5
  stop_when_idle: true
commands:
  - {time_s: 30, boat: alpha, station_keep: meet, radius_m: 4}
  - {boat: bravo, path: [L1, deep, [180, 50]], speed_mps: 1.2, radius_m: 2.5}
  - {time_s: 0, boat: alpha, goto: dock}
  - {time_s: 30, boat: bravo, stop: true}
)";

TEST(ScenarioLoad, EveryFieldIsParsed) {
  TempDir dir;
  dir.write("models/b.urdf", "placeholder");
  const std::string path = dir.write("full.yaml", kFull);
  const ScenarioSpec s = load_scenario(path);
  EXPECT_EQ(s.name, "everything");
  EXPECT_EQ(s.description, "every key of the format");
  EXPECT_EQ(s.source_path, path);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front().format();

  const WorldSpec& w = s.world;
  EXPECT_EQ(w.name, "pond");
  EXPECT_EQ(w.source_path, path);
  ASSERT_EQ(w.water.points.size(), 4u);
  EXPECT_EQ(w.water.points[2], Vec2(200, 100));
  ASSERT_EQ(w.islands.size(), 2u);
  EXPECT_EQ(w.islands[0].name, "rock");
  EXPECT_EQ(w.islands[0].where.line, 8);
  EXPECT_EQ(w.islands[1].name, "island2");
  EXPECT_EQ(w.islands[1].polygon.points[2], Vec2(25, 28));
  ASSERT_EQ(w.obstacles.size(), 1u);
  EXPECT_EQ(w.obstacles[0].name, "pier");

  const auto* uniform = std::get_if<UniformCurrent>(&w.current.field);
  ASSERT_NE(uniform, nullptr);
  EXPECT_EQ(uniform->velocity_mps, Vec2(0.1, -0.05));
  ASSERT_TRUE(w.current.variation.has_value());
  EXPECT_DOUBLE_EQ(w.current.variation->amplitude, 0.5);
  EXPECT_DOUBLE_EQ(w.current.variation->period_s, 120.0);
  EXPECT_DOUBLE_EQ(w.current.variation->phase_rad, std::numbers::pi / 2);

  EXPECT_EQ(w.wind.mean_velocity_mps, Vec2(3, 1));
  EXPECT_DOUBLE_EQ(w.wind.gust_stddev_mps, 0.5);
  EXPECT_DOUBLE_EQ(w.wind.gust_time_constant_s, 8.0);

  ASSERT_EQ(w.recharge_stations.size(), 1u);
  EXPECT_EQ(w.recharge_stations[0].name, "dock");
  EXPECT_EQ(w.recharge_stations[0].position_m, Vec2(10, 90));
  EXPECT_EQ(w.recharge_stations[0].where.line, 19);
  ASSERT_EQ(w.assembly_points.size(), 1u);
  EXPECT_EQ(w.assembly_points[0].name, "meet");
  ASSERT_TRUE(w.base_station.has_value());
  EXPECT_EQ(w.base_station->name, "hq");
  EXPECT_EQ(w.base_station->position_m, Vec2(0, 50));
  EXPECT_DOUBLE_EQ(w.base_station->radio_range_m, 150.0);
  ASSERT_EQ(w.areas.size(), 1u);
  EXPECT_EQ(w.areas[0].name, "rapids");
  EXPECT_EQ(w.areas[0].kind, "dangerous");
  EXPECT_EQ(w.areas[0].polygon.points.size(), 4u);
  ASSERT_EQ(w.locations.size(), 3u);
  EXPECT_EQ(w.locations[0].name, "L1");
  EXPECT_EQ(w.locations[1].name, "deep");
  EXPECT_EQ(w.locations[2].name, "L3");
  EXPECT_EQ(w.locations[2].position_m, Vec2(170, 20));

  ASSERT_EQ(s.boats.size(), 2u);
  EXPECT_EQ(s.boats[0].name, "alpha");
  EXPECT_EQ(s.boats[0].model_path, dir.file("boat.urdf"));
  EXPECT_EQ(s.boats[0].position_m, Vec2(50, 50));
  EXPECT_DOUBLE_EQ(s.boats[0].yaw_rad, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(s.boats[0].battery_fraction, 0.75);
  EXPECT_EQ(s.boats[0].where.line, 32);
  EXPECT_EQ(s.boats[1].model_path, dir.file("models/b.urdf"));
  EXPECT_DOUBLE_EQ(s.boats[1].yaw_rad, -1.5);
  EXPECT_DOUBLE_EQ(s.boats[1].battery_fraction, 1.0);

  EXPECT_EQ(s.sim.fidelity, Fidelity::kPlanar);
  EXPECT_DOUBLE_EQ(s.sim.dt_s, 1.0 / 50.0);
  EXPECT_EQ(s.sim.seed, 42u);
  EXPECT_DOUBLE_EQ(s.sim.duration_s, 120.0);
  EXPECT_DOUBLE_EQ(s.sim.control_rate_hz, 10.0);
  EXPECT_DOUBLE_EQ(s.sim.record_rate_hz, 5.0);
  EXPECT_TRUE(s.sim.stop_when_idle);

  // Sorted by time, stable: at t = 0 bravo's path (no time_s) before alpha's goto, as in the file.
  ASSERT_EQ(s.commands.size(), 4u);
  EXPECT_EQ(s.commands[0].boat, "bravo");
  EXPECT_EQ(s.commands[0].kind, CommandKind::kPath);
  ASSERT_EQ(s.commands[0].points_m.size(), 3u);
  EXPECT_EQ(s.commands[0].points_m[0], Vec2(40, 40));
  EXPECT_EQ(s.commands[0].points_m[1], Vec2(130, 30));
  EXPECT_EQ(s.commands[0].points_m[2], Vec2(180, 50));
  EXPECT_DOUBLE_EQ(*s.commands[0].speed_mps, 1.2);
  EXPECT_DOUBLE_EQ(*s.commands[0].radius_m, 2.5);
  EXPECT_EQ(s.commands[1].boat, "alpha");
  EXPECT_EQ(s.commands[1].kind, CommandKind::kGoto);
  EXPECT_EQ(s.commands[1].points_m, std::vector<Vec2>{Vec2(10, 90)});
  EXPECT_FALSE(s.commands[1].speed_mps.has_value());
  EXPECT_EQ(s.commands[2].kind, CommandKind::kStationKeep);
  EXPECT_EQ(s.commands[2].points_m, std::vector<Vec2>{Vec2(60, 80)});
  EXPECT_DOUBLE_EQ(*s.commands[2].radius_m, 4.0);
  EXPECT_DOUBLE_EQ(s.commands[2].time_s, 30.0);
  EXPECT_EQ(s.commands[3].kind, CommandKind::kStop);
  EXPECT_EQ(s.commands[3].boat, "bravo");
  EXPECT_TRUE(s.commands[3].points_m.empty());
  EXPECT_EQ(s.commands[3].where.line, 46);
}

TEST(ScenarioLoad, DefaultsWhenSectionsAreLeftOut) {
  TempDir dir;
  const ScenarioSpec s =
      load_scenario(dir.write("mini.yaml", testing::square_world() + testing::kOneBoat));
  EXPECT_EQ(s.name, "mini");
  EXPECT_EQ(s.world.name, "mini");
  EXPECT_TRUE(std::holds_alternative<UniformCurrent>(s.world.current.field));
  EXPECT_EQ(std::get<UniformCurrent>(s.world.current.field).velocity_mps, Vec2(0, 0));
  EXPECT_FALSE(s.world.current.variation.has_value());
  EXPECT_EQ(s.world.wind.mean_velocity_mps, Vec2(0, 0));
  EXPECT_FALSE(s.world.base_station.has_value());
  EXPECT_EQ(s.sim.fidelity, Fidelity::kFull);
  EXPECT_DOUBLE_EQ(s.sim.dt_s, 1.0 / 240.0);
  EXPECT_EQ(s.sim.seed, 1u);
  EXPECT_DOUBLE_EQ(s.sim.duration_s, 300.0);
  EXPECT_DOUBLE_EQ(s.sim.control_rate_hz, 20.0);
  EXPECT_DOUBLE_EQ(s.sim.record_rate_hz, 10.0);
  EXPECT_FALSE(s.sim.stop_when_idle);
  EXPECT_DOUBLE_EQ(s.boats[0].yaw_rad, 0.0);
  EXPECT_TRUE(s.commands.empty());
}

TEST(ScenarioLoad, PlanarFidelityDefaultsTo40Hz) {
  TempDir dir;
  const ScenarioSpec s = load_scenario(dir.write(
      "p.yaml", testing::square_world() + testing::kOneBoat + "sim: {fidelity: planar}\n"));
  EXPECT_DOUBLE_EQ(s.sim.dt_s, 1.0 / 40.0);
}

TEST(ScenarioLoad, LoadsFromTextWithRelativePaths) {
  TempDir dir;
  const ScenarioSpec s =
      load_scenario_text(testing::square_world() + testing::kOneBoat, dir.file("virtual.yaml"));
  EXPECT_EQ(s.boats[0].model_path, dir.file("boat.urdf"));
  EXPECT_EQ(s.source_path, dir.file("virtual.yaml"));
}

TEST(ScenarioLoad, WarningsAreKeptOnTheSpec) {
  TempDir dir;
  const std::string w = testing::load_warnings(
      dir, testing::square_world("  islands: [[[40, 40], [60, 40], [60, 60], [40, 60]]]\n") +
               "boats:\n  - {name: a, model: boat.urdf, position: [10, 10]}\n"
               "sim: {duration_s: 100, control_rate_hz: 25}\n"
               "commands:\n"
               "  - {boat: a, path: [[20, 50], [80, 50]]}\n"
               "  - {time_s: 200, boat: a, stop: true}\n");
  const std::string p = dir.file("s.yaml");
  EXPECT_EQ(w, p +
                   ":7:41: warning: sim.control_rate_hz 25 Hz does not divide the physics rate "
                   "(240 Hz); it runs every 10 ticks (24 Hz)\n" +
                   p +
                   ":9:5: warning: commands[0]: the leg from point 0 to 1 crosses 'island1'\n"
                   "  hint: the boat will run aground there; add a waypoint around it\n" +
                   p +
                   ":10:14: warning: command at 200 s comes after the end of the run (100 s) "
                   "and never runs");
}

TEST(ScenarioLoad, ScenarioWithoutAnyErrorLeavesNoWarnings) {
  TempDir dir;
  EXPECT_EQ(testing::load_warnings(dir, testing::square_world() + testing::kOneBoat), "");
}

}  // namespace
}  // namespace flotilla::world

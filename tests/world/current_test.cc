// Current fields and wind: every variant is read into its spec, and their errors.
#include <gtest/gtest.h>

#include "engine/world/scenario_loader.h"
#include "tests/world/scenario_test_util.h"

namespace flotilla::world {
namespace {

using testing::load_errors;
using testing::square_world;
using testing::TempDir;

ScenarioSpec load_with(const TempDir& dir, const std::string& world_extra) {
  return load_scenario(dir.write("c.yaml", square_world(world_extra) + testing::kOneBoat));
}

TEST(Current, River) {
  TempDir dir;
  const ScenarioSpec s =
      load_with(dir,
                "  current: {type: river, from: [0, 50], to: [100, 50], half_width_m: 40,"
                " max_speed_mps: 0.8}\n");
  const auto* r = std::get_if<RiverCurrent>(&s.world.current.field);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->from_m, Vec2(0, 50));
  EXPECT_EQ(r->to_m, Vec2(100, 50));
  EXPECT_DOUBLE_EQ(r->half_width_m, 40.0);
  EXPECT_DOUBLE_EQ(r->max_speed_mps, 0.8);
}

TEST(Current, Vortex) {
  TempDir dir;
  const ScenarioSpec s = load_with(
      dir, "  current: {type: vortex, centre: [50, 50], core_radius_m: 12, max_speed_mps: -0.4}\n");
  const auto* v = std::get_if<VortexCurrent>(&s.world.current.field);
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->centre_m, Vec2(50, 50));
  EXPECT_DOUBLE_EQ(v->core_radius_m, 12.0);
  EXPECT_DOUBLE_EQ(v->max_speed_mps, -0.4);  // clockwise
}

TEST(Current, GridFromCsvRelativeToTheScenario) {
  TempDir dir;
  dir.write("fields/g.csv",
            "# a 3 x 2 grid\nx_m,y_m,u_mps,v_mps\n"
            "0,0,0.1,0\n50,0,0.2,0\n100,0,0.3,0\n"
            "100,50,0.6,0.1\n0,50,0.4,0.1\n50,50,0.5,0.1\n");
  const ScenarioSpec s = load_with(dir, "  current: {type: grid, file: fields/g.csv}\n");
  const auto* g = std::get_if<GridCurrent>(&s.world.current.field);
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->source_path, dir.file("fields/g.csv"));
  EXPECT_EQ(g->nx, 3);
  EXPECT_EQ(g->ny, 2);
  EXPECT_DOUBLE_EQ(g->spacing_m, 50.0);
  EXPECT_EQ(g->origin_m, Vec2(0, 0));
  ASSERT_EQ(g->samples.size(), 6u);
  EXPECT_EQ(g->samples[2], Vec2(0.3, 0));            // ix 2, iy 0
  EXPECT_EQ(g->samples[1 * 3 + 0], Vec2(0.4, 0.1));  // ix 0, iy 1
  // The grid spans y 0..50 only: the loader warns that the water is not covered.
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0].format(),
            dir.file("c.yaml") +
                ":4:12: warning: the current grid (0, 0) - (100, 50) does not cover the water area "
                "(0, 0) - (100, 100)\n  hint: outside the grid the nearest edge sample is used");
}

TEST(Current, TimeVariationWithPhaseInRadians) {
  TempDir dir;
  const ScenarioSpec s =
      load_with(dir,
                "  current:\n    type: uniform\n    velocity_mps: [0, 0.2]\n"
                "    variation: {amplitude: 1.0, period_s: 44700, phase_rad: 0.5}\n");
  ASSERT_TRUE(s.world.current.variation);
  EXPECT_DOUBLE_EQ(s.world.current.variation->amplitude, 1.0);
  EXPECT_DOUBLE_EQ(s.world.current.variation->period_s, 44700.0);
  EXPECT_DOUBLE_EQ(s.world.current.variation->phase_rad, 0.5);
}

// ---- errors ----

TEST(CurrentError, UnknownTypeWithHint) {
  TempDir dir;
  EXPECT_EQ(load_errors(dir, square_world("  current: {type: rivr}\n") + testing::kOneBoat),
            dir.file("s.yaml") +
                ":4:19: error: world.current.type: unknown current type 'rivr'\n"
                "  hint: did you mean 'river'?");
}

TEST(CurrentError, MissingType) {
  TempDir dir;
  EXPECT_EQ(
      load_errors(dir, square_world("  current: {velocity_mps: [1, 0]}\n") + testing::kOneBoat),
      dir.file("s.yaml") + ":4:12: error: world.current is missing the key 'type'");
}

TEST(CurrentError, KeyOfAnotherTypeIsUnknown) {
  TempDir dir;
  EXPECT_EQ(load_errors(dir, square_world("  current: {type: uniform, velocity_mps: [1, 0],"
                                          " half_width_m: 3}\n") +
                                 testing::kOneBoat),
            dir.file("s.yaml") +
                ":4:50: error: unknown key 'half_width_m' in world.current\n"
                "  hint: allowed keys: type, variation, velocity_mps");
}

TEST(CurrentError, RiverWithoutDirection) {
  TempDir dir;
  EXPECT_EQ(
      load_errors(dir, square_world("  current: {type: river, from: [0, 50], to: [0, 50],"
                                    " half_width_m: 10, max_speed_mps: 1}\n") +
                           testing::kOneBoat),
      dir.file("s.yaml") +
          ":4:45: error: world.current.to must differ from world.current.from\n"
          "  hint: from -> to gives the direction of the flow along the channel's centre line");
}

TEST(CurrentError, RiverNonPositiveHalfWidth) {
  TempDir dir;
  EXPECT_EQ(load_errors(dir, square_world("  current: {type: river, from: [0, 50], to: [9, 50],"
                                          " half_width_m: 0, max_speed_mps: 1}\n") +
                                 testing::kOneBoat),
            dir.file("s.yaml") + ":4:68: error: world.current.half_width_m must be > 0, got 0");
}

TEST(CurrentError, RiverNegativeSpeed) {
  TempDir dir;
  EXPECT_EQ(load_errors(dir, square_world("  current: {type: river, from: [0, 50], to: [9, 50],"
                                          " half_width_m: 5, max_speed_mps: -1}\n") +
                                 testing::kOneBoat),
            dir.file("s.yaml") + ":4:86: error: world.current.max_speed_mps must be >= 0, got -1");
}

TEST(CurrentError, VortexNonPositiveCore) {
  TempDir dir;
  EXPECT_EQ(load_errors(dir, square_world("  current: {type: vortex, centre: [5, 5],"
                                          " core_radius_m: -2, max_speed_mps: 1}\n") +
                                 testing::kOneBoat),
            dir.file("s.yaml") + ":4:58: error: world.current.core_radius_m must be > 0, got -2");
}

TEST(CurrentError, VelocityNeedsTwoNumbers) {
  TempDir dir;
  EXPECT_EQ(load_errors(dir, square_world("  current: {type: uniform, velocity_mps: [1, 0, 2]}\n") +
                                 testing::kOneBoat),
            dir.file("s.yaml") +
                ":4:42: error: world.current.velocity_mps must be a list of 2 "
                "numbers, got a list of 3");
}

TEST(CurrentError, GridFileMissing) {
  TempDir dir;
  EXPECT_EQ(load_errors(
                dir, square_world("  current: {type: grid, file: none.csv}\n") + testing::kOneBoat),
            dir.file("s.yaml") +
                ":4:31: error: current grid file 'none.csv' not found\n"
                "  hint: resolved to '" +
                dir.file("none.csv") + "'; paths are relative to the file that names them");
}

TEST(CurrentError, VariationPeriodMustBePositive) {
  TempDir dir;
  EXPECT_EQ(
      load_errors(dir, square_world("  current: {type: uniform, velocity_mps: [1, 0],"
                                    " variation: {amplitude: 0.2, period_s: 0}}\n") +
                           testing::kOneBoat),
      dir.file("s.yaml") + ":4:88: error: world.current.variation.period_s must be > 0, got 0");
}

TEST(CurrentError, VariationNegativeAmplitude) {
  TempDir dir;
  EXPECT_EQ(load_errors(dir, square_world("  current: {type: uniform, velocity_mps: [1, 0],"
                                          " variation: {amplitude: -0.2, period_s: 10}}\n") +
                                 testing::kOneBoat),
            dir.file("s.yaml") +
                ":4:73: error: world.current.variation.amplitude must be >= 0, got -0.2");
}

TEST(CurrentError, VariationPhaseGivenTwice) {
  TempDir dir;
  EXPECT_EQ(load_errors(dir, square_world("  current: {type: uniform, velocity_mps: [1, 0],"
                                          " variation: {amplitude: 0.2, period_s: 10,"
                                          " phase_deg: 3, phase_rad: 1}}\n") +
                                 testing::kOneBoat),
            dir.file("s.yaml") + ":4:117: error: give either phase_deg or phase_rad, not both");
}

TEST(WindError, NegativeGust) {
  TempDir dir;
  EXPECT_EQ(load_errors(dir, square_world("  wind: {gust_stddev_mps: -1}\n") + testing::kOneBoat),
            dir.file("s.yaml") + ":4:27: error: world.wind.gust_stddev_mps must be >= 0, got -1");
}

TEST(WindError, NonPositiveTimeConstant) {
  TempDir dir;
  EXPECT_EQ(
      load_errors(dir, square_world("  wind: {gust_time_constant_s: 0}\n") + testing::kOneBoat),
      dir.file("s.yaml") + ":4:32: error: world.wind.gust_time_constant_s must be > 0, got 0");
}

TEST(WindError, UnknownKey) {
  TempDir dir;
  EXPECT_EQ(load_errors(dir, square_world("  wind: {speed_mps: 3}\n") + testing::kOneBoat),
            dir.file("s.yaml") +
                ":4:10: error: unknown key 'speed_mps' in world.wind\n"
                "  hint: allowed keys: gust_stddev_mps, gust_time_constant_s, "
                "velocity_mps");
}

}  // namespace
}  // namespace flotilla::world

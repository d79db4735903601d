// One test per error of the world section and of the file as a whole, with its exact text,
// file, line and column (issue 2, test 10).
#include <gtest/gtest.h>

#include "engine/world/scenario_loader.h"
#include "tests/world/scenario_test_util.h"

namespace flotilla::world {
namespace {

using testing::kOneBoat;
using testing::load_errors;
using testing::square_world;
using testing::TempDir;

class WorldError : public ::testing::Test {
 protected:
  std::string at(int line, int col) const { return testing::error_at(dir_, line, col); }
  std::string errors(const std::string& text) const { return load_errors(dir_, text); }
  std::string world_errors(const std::string& world_extra) const {
    return errors(square_world(world_extra) + kOneBoat);
  }
  TempDir dir_;
};

TEST_F(WorldError, MissingFile) {
  try {
    load_scenario(dir_.file("absent.yaml"));
    FAIL() << "expected LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        dir_.file("absent.yaml") +
            ": error: cannot read scenario file\n"
            "  hint: check the path; built-in scenarios are named builtin:worlds/<name>.yaml");
  }
}

TEST_F(WorldError, YamlSyntax) {
  EXPECT_EQ(errors("format: flotilla-scenario/1\nworld: {water: [1, 2}\n"),
            at(2, 21) + "invalid YAML: illegal flow end");
}

TEST_F(WorldError, NotAMapping) {
  EXPECT_EQ(errors("- 1\n- 2\n"),
            at(1, 1) + "a scenario file must be a mapping of sections (world:, boats:, ...)");
}

TEST_F(WorldError, MissingFormat) {
  EXPECT_EQ(
      errors("world:\n  water: [[0, 0], [100, 0], [100, 100], [0, 100]]\n" + std::string(kOneBoat)),
      at(1, 1) +
          "scenario file is missing the key 'format'\n"
          "  hint: start the file with 'format: flotilla-scenario/1'");
}

TEST_F(WorldError, UnknownFormatVersion) {
  EXPECT_EQ(errors("format: flotilla-scenario/2\nworld:\n  water: [[0, 0], [100, 0], [0, 100]]\n" +
                   std::string(kOneBoat)),
            at(1, 9) +
                "unsupported format 'flotilla-scenario/2'\n"
                "  hint: this version of Flotilla reads 'flotilla-scenario/1'");
}

TEST_F(WorldError, UnknownTopLevelKey) {
  EXPECT_EQ(errors(square_world() + kOneBoat + "comands: []\n"),
            at(6, 1) + "unknown key 'comands' in scenario\n  hint: did you mean 'commands'?");
}

TEST_F(WorldError, UnknownWorldKey) {
  EXPECT_EQ(world_errors("  isles: []\n"),
            at(4, 3) + "unknown key 'isles' in world\n  hint: did you mean 'islands'?");
}

TEST_F(WorldError, MissingWorld) {
  EXPECT_EQ(errors("format: flotilla-scenario/1\n" + std::string(kOneBoat)),
            at(1, 1) + "scenario is missing the key 'world'");
}

TEST_F(WorldError, WorldNotAMapping) {
  EXPECT_EQ(errors("format: flotilla-scenario/1\nworld: [1, 2]\n" + std::string(kOneBoat)),
            at(2, 8) + "world must be a mapping (key: value), got a list");
}

TEST_F(WorldError, IncludeNotAString) {
  EXPECT_EQ(errors(square_world() + kOneBoat + "include: {a: 1}\n"),
            at(6, 10) + "include must be a string, got a mapping");
}

TEST_F(WorldError, MissingWater) {
  EXPECT_EQ(errors("format: flotilla-scenario/1\nworld:\n  name: x\n" + std::string(kOneBoat)),
            at(3, 3) + "world is missing the key 'water'");
}

TEST_F(WorldError, WrongTypeOfName) {
  EXPECT_EQ(world_errors("  name: [a, b]\n"), at(4, 9) + "world.name must be a string, got a list");
}

TEST_F(WorldError, PolygonNotAList) {
  EXPECT_EQ(errors("format: flotilla-scenario/1\nworld:\n  water: big\n" + std::string(kOneBoat)),
            at(3, 10) +
                "world.water must be a list of [x, y] points\n"
                "  hint: write a polygon as [[x1, y1], [x2, y2], [x3, y3], ...] in metres");
}

TEST_F(WorldError, PolygonPointNotANumber) {
  EXPECT_EQ(errors("format: flotilla-scenario/1\nworld:\n  water: [[0, 0], [100, x], [0, 100]]\n" +
                   std::string(kOneBoat)),
            at(3, 25) + "world.water[1][1] must be a number, got 'x'");
}

TEST_F(WorldError, PolygonWithTooFewPoints) {
  EXPECT_EQ(errors("format: flotilla-scenario/1\nworld:\n  water: [[0, 0], [100, 0]]\n" +
                   std::string(kOneBoat)),
            at(3, 10) + "world.water needs at least 3 points, got 2");
}

TEST_F(WorldError, SelfIntersectingPolygonNamesTheEdges) {
  EXPECT_EQ(errors("format: flotilla-scenario/1\nworld:\n"
                   "  water: [[0, 0], [100, 0], [0, 100], [100, 100]]\n" +
                   std::string(kOneBoat)),
            at(3, 19) +
                "world.water self-intersects: edge 1 (point 1 -> 2) crosses edge 3 "
                "(point 3 -> 0)\n"
                "  hint: list the points in order around the shape; edges may only meet "
                "at shared corners");
}

TEST_F(WorldError, ClosedPolygonRepeatsItsFirstPoint) {
  EXPECT_EQ(errors("format: flotilla-scenario/1\nworld:\n"
                   "  water: [[0, 0], [100, 0], [100, 100], [0, 100], [0, 0]]\n" +
                   std::string(kOneBoat)),
            at(3, 51) +
                "world.water: the last point repeats the first (0, 0)\n"
                "  hint: polygons close by themselves; leave out the last point");
}

TEST_F(WorldError, PolygonRepeatsAPoint) {
  EXPECT_EQ(errors("format: flotilla-scenario/1\nworld:\n"
                   "  water: [[0, 0], [100, 0], [100, 0], [100, 100], [0, 100]]\n" +
                   std::string(kOneBoat)),
            at(3, 29) + "world.water: point 2 repeats point 1 (100, 0)");
}

TEST_F(WorldError, DuplicateKey) {
  EXPECT_EQ(errors(square_world() + kOneBoat + "sim: {seed: 1}\nsim: {seed: 2}\n"),
            at(7, 1) +
                "duplicate key 'sim' in scenario\n"
                "  hint: first given at line 6; only one of them would be used");
}

TEST_F(WorldError, ZeroAreaPolygon) {
  EXPECT_EQ(errors("format: flotilla-scenario/1\nworld:\n  water: [[0, 0], [50, 0], [100, 0]]\n" +
                   std::string(kOneBoat)),
            at(3, 10) + "world.water has zero area\n  hint: its points all lie on one line");
}

TEST_F(WorldError, IslandPolygonSelfIntersects) {
  EXPECT_EQ(world_errors("  islands:\n    - name: rock\n"
                         "      polygon: [[10, 10], [20, 10], [10, 20], [20, 20]]\n"),
            at(6, 27) +
                "world.islands[0].polygon self-intersects: edge 1 (point 1 -> 2) crosses "
                "edge 3 (point 3 -> 0)\n"
                "  hint: list the points in order around the shape; edges may only meet "
                "at shared corners");
}

TEST_F(WorldError, IslandOutsideTheWater) {
  EXPECT_EQ(
      world_errors("  islands:\n    - {name: rock, polygon: [[110, 10], [120, 10], [115, 20]]}\n"),
      at(5, 30) +
          "island 'rock' is not inside the water area: point 0 (110, 10) is outside\n"
          "  hint: islands are land inside world.water; use obstacles for land on the "
          "shore");
}

TEST_F(WorldError, IslandCrossingTheShore) {
  // Every corner is on the water, but the edge 0 -> 1 cuts through the notch of the shore.
  EXPECT_EQ(
      errors("format: flotilla-scenario/1\nworld:\n"
             "  water: [[0, 0], [100, 0], [100, 100], [50, 40], [0, 100]]\n"
             "  islands: [[[20, 60], [80, 60], [50, 30]]]\n" +
             std::string(kOneBoat).replace(std::string(kOneBoat).find("[50, 50]"), 8, "[50, 10]")),
      at(4, 14) +
          "island 'island1' crosses the shore: its edge 0 meets edge 2 of "
          "world.water\n"
          "  hint: islands are land inside world.water; use obstacles for land on the "
          "shore");
}

TEST_F(WorldError, IslandWithoutPolygon) {
  EXPECT_EQ(world_errors("  islands:\n    - {name: rock}\n"),
            at(5, 7) + "world.islands[0] is missing the key 'polygon'");
}

TEST_F(WorldError, DuplicatePointNames) {
  EXPECT_EQ(world_errors("  recharge_stations:\n    - {name: dock, position: [10, 10]}\n"
                         "  assembly_points:\n    - {name: dock, position: [20, 20]}\n"),
            at(7, 7) +
                "duplicate name 'dock': already used by the recharge station 'dock'\n"
                "  hint: first defined at " +
                dir_.file("s.yaml") + ":5:7; world names must be unique");
}

TEST_F(WorldError, AutoLocationNameClashesWithAnExplicitOne) {
  EXPECT_EQ(world_errors("  locations:\n    - [10, 10]\n    - {name: L1, position: [20, 20]}\n"),
            at(6, 7) +
                "duplicate name 'L1': already used by the location 'L1'\n"
                "  hint: first defined at " +
                dir_.file("s.yaml") + ":5:7; world names must be unique");
}

TEST_F(WorldError, DuplicateAreaAndIslandName) {
  EXPECT_EQ(world_errors("  islands:\n    - {name: rock, polygon: [[10, 10], [20, 10], [15, 20]]}\n"
                         "  areas:\n    - {name: rock, kind: dangerous,"
                         " polygon: [[60, 60], [70, 60], [65, 70]]}\n"),
            at(7, 7) +
                "duplicate name 'rock': already used by the island 'rock'\n"
                "  hint: first defined at " +
                dir_.file("s.yaml") + ":5:7; world names must be unique");
}

TEST_F(WorldError, EmptyName) {
  EXPECT_EQ(world_errors("  assembly_points:\n    - {name: '', position: [10, 10]}\n"),
            at(5, 7) + "assembly point '' has an empty name");
}

TEST_F(WorldError, RechargeStationOutsideTheWater) {
  EXPECT_EQ(world_errors("  recharge_stations:\n    - {name: dock, position: [-5, 50]}\n"),
            at(5, 7) +
                "recharge station 'dock' is on land: (-5, 50) is outside the water area\n"
                "  hint: move it onto the water; the nearest shore is 5 m away");
}

TEST_F(WorldError, AssemblyPointOnAnIsland) {
  EXPECT_EQ(world_errors("  islands:\n    - {name: rock, polygon: [[10, 10], [30, 10], [30, 30],"
                         " [10, 30]]}\n"
                         "  assembly_points:\n    - {name: meet, position: [20, 12]}\n"),
            at(7, 7) +
                "assembly point 'meet' is on land: (20, 12) is inside island 'rock'\n"
                "  hint: move it onto the water; the nearest shore is 2 m away");
}

TEST_F(WorldError, LocationInsideAnObstacle) {
  EXPECT_EQ(world_errors("  obstacles:\n    - {name: pier, polygon: [[0, 40], [20, 40], [20, 42],"
                         " [0, 42]]}\n"
                         "  locations: [[5, 41]]\n"),
            at(6, 15) +
                "location 'L1' is on land: (5, 41) is inside obstacle 'pier'\n"
                "  hint: move it onto the water; the nearest shore is 1 m away");
}

TEST_F(WorldError, NamedPointWithoutPosition) {
  EXPECT_EQ(world_errors("  recharge_stations:\n    - {name: dock}\n"),
            at(5, 7) + "world.recharge_stations[0] is missing the key 'position'");
}

TEST_F(WorldError, PointWithThreeCoordinates) {
  EXPECT_EQ(world_errors("  locations: [[1, 2, 3]]\n"),
            at(4, 15) + "world.locations[0] must be a list of 2 numbers, got a list of 3");
}

TEST_F(WorldError, AreaWithoutKind) {
  EXPECT_EQ(
      world_errors("  areas:\n    - {name: rapids, polygon: [[60, 60], [70, 60], [65, 70]]}\n"),
      at(5, 7) + "world.areas[0] is missing the key 'kind'");
}

TEST_F(WorldError, BaseStationRadioRangeMustBePositive) {
  EXPECT_EQ(world_errors("  base_station: {position: [0, 0], radio_range_m: -10}\n"),
            at(4, 51) + "world.base_station.radio_range_m must be > 0, got -10");
}

TEST_F(WorldError, BaseStationRadioRangeNotANumber) {
  EXPECT_EQ(world_errors("  base_station: {position: [0, 0], radio_range_m: far}\n"),
            at(4, 51) + "world.base_station.radio_range_m must be a number, got 'far'");
}

TEST_F(WorldError, AllErrorsAreReportedAtOnce) {
  const std::string e = world_errors("  isles: []\n  wind: {gust_stddev_mps: -1}\n");
  EXPECT_EQ(e, at(5, 27) + "world.wind.gust_stddev_mps must be >= 0, got -1\n" + at(4, 3) +
                   "unknown key 'isles' in world\n  hint: did you mean 'islands'?");
}

TEST(WorldWarning, ObstacleOutsideTheWater) {
  TempDir dir;
  EXPECT_EQ(testing::load_warnings(
                dir, square_world("  obstacles: [[[200, 0], [210, 0], [205, 5]]]\n") + kOneBoat),
            dir.file("s.yaml") +
                ":4:15: warning: obstacle 'obstacle1' lies outside the water area\n"
                "  hint: it can never be hit; remove it or fix its coordinates");
}

}  // namespace
}  // namespace flotilla::world

// `include:`: key-by-key merging, list and scalar replacement, type changes, removal with null,
// nested includes, cycles, and error locations inside included files.
#include <gtest/gtest.h>

#include "engine/world/scenario_loader.h"
#include "tests/world/scenario_test_util.h"

namespace flotilla::world {
namespace {

using testing::load_errors;
using testing::TempDir;

constexpr const char* kBase = R"(format: flotilla-scenario/1
name: base
world:
  water: [[0, 0], [100, 0], [100, 100], [0, 100]]
  current: {type: uniform, velocity_mps: [0.1, 0]}
  wind: {velocity_mps: [2, 0], gust_stddev_mps: 0.4}
  locations: [[10, 10], [20, 20]]
boats:
  - {name: a, model: boat.urdf, position: [50, 50]}
sim: {fidelity: planar, seed: 3, duration_s: 60}
)";

TEST(Include, OverridesMergeMappingsAndReplaceListsAndScalars) {
  TempDir dir;
  dir.write("base.yaml", kBase);
  const ScenarioSpec s = load_scenario(dir.write("top.yaml", R"(format: flotilla-scenario/1
include: base.yaml
world:
  wind: {gust_stddev_mps: 1.5}
  locations: [[30, 30]]
sim: {seed: 9}
)"));
  EXPECT_EQ(s.name, "base");                              // inherited scalar
  EXPECT_EQ(s.world.wind.mean_velocity_mps, Vec2(2, 0));  // merged mapping keeps the rest
  EXPECT_DOUBLE_EQ(s.world.wind.gust_stddev_mps, 1.5);
  ASSERT_EQ(s.world.locations.size(), 1u);  // lists replace
  EXPECT_EQ(s.world.locations[0].position_m, Vec2(30, 30));
  EXPECT_EQ(s.world.locations[0].where.path, dir.file("top.yaml"));
  EXPECT_EQ(s.sim.fidelity, Fidelity::kPlanar);
  EXPECT_EQ(s.sim.seed, 9u);
  EXPECT_DOUBLE_EQ(s.sim.duration_s, 60.0);
  ASSERT_EQ(s.boats.size(), 1u);
  EXPECT_EQ(s.boats[0].model_path, dir.file("boat.urdf"));
  EXPECT_EQ(s.boats[0].where.path, dir.file("base.yaml"));
  EXPECT_EQ(s.world.source_path, dir.file("base.yaml"));
  EXPECT_EQ(s.source_path, dir.file("top.yaml"));
}

TEST(Include, AnotherCurrentTypeReplacesTheInheritedCurrent) {
  TempDir dir;
  dir.write("base.yaml", kBase);
  const ScenarioSpec s = load_scenario(dir.write("top.yaml", R"(format: flotilla-scenario/1
include: base.yaml
world:
  current: {type: vortex, centre: [50, 50], core_radius_m: 5, max_speed_mps: 0.3}
)"));
  const auto* v = std::get_if<VortexCurrent>(&s.world.current.field);
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->centre_m, Vec2(50, 50));
}

TEST(Include, NullRemovesAnInheritedValue) {
  TempDir dir;
  dir.write("base.yaml", kBase);
  const ScenarioSpec s = load_scenario(dir.write("top.yaml", R"(format: flotilla-scenario/1
include: base.yaml
world:
  wind: null
  locations: ~
)"));
  EXPECT_EQ(s.world.wind.mean_velocity_mps, Vec2(0, 0));
  EXPECT_TRUE(s.world.locations.empty());
}

TEST(Include, NestedIncludesAndListsOfIncludesApplyInOrder) {
  TempDir dir;
  dir.write("worlds/base.yaml", kBase);
  dir.write("boat.urdf", "x");
  dir.write("worlds/boat.urdf", "x");
  dir.write("worlds/mid.yaml", "format: flotilla-scenario/1\ninclude: base.yaml\nsim: {seed: 5}\n");
  dir.write("other.yaml", "format: flotilla-scenario/1\nsim: {seed: 6, duration_s: 30}\n");
  const ScenarioSpec s = load_scenario(dir.write(
      "top.yaml", "format: flotilla-scenario/1\ninclude: [worlds/mid.yaml, other.yaml]\n"));
  EXPECT_EQ(s.sim.seed, 6u);  // the later include wins over the earlier one
  EXPECT_DOUBLE_EQ(s.sim.duration_s, 30.0);
  EXPECT_EQ(s.sim.fidelity, Fidelity::kPlanar);
  EXPECT_EQ(s.boats[0].model_path, dir.file("worlds/boat.urdf"));  // relative to its own file
}

TEST(Include, ErrorInAnIncludedFilePointsAtThatFile) {
  TempDir dir;
  dir.write("base.yaml", R"(format: flotilla-scenario/1
world:
  water: [[0, 0], [100, 0], [100, 100], [0, 100]]
  wind: {velocity_mps: [2, 0], gust_time_constnt_s: 3}
)");
  EXPECT_EQ(load_errors(dir, "format: flotilla-scenario/1\ninclude: base.yaml\n" +
                                 std::string(testing::kOneBoat)),
            dir.file("base.yaml") +
                ":4:32: error: unknown key 'gust_time_constnt_s' in world.wind\n"
                "  hint: did you mean 'gust_time_constant_s'?");
}

TEST(Include, WrongTypeOfAnInheritedValueIsReportedWhereItWasWritten) {
  TempDir dir;
  dir.write("base.yaml", R"(format: flotilla-scenario/1
world:
  water: [[0, 0], [100, 0], [100, 100], [0, 100]]
sim:
  duration_s: long
)");
  EXPECT_EQ(load_errors(dir,
                        "format: flotilla-scenario/1\ninclude: base.yaml\n"
                        "sim: {seed: 2}\n" +
                            std::string(testing::kOneBoat)),
            dir.file("base.yaml") + ":5:15: error: sim.duration_s must be a number, got 'long'");
}

TEST(Include, BoatOnLandOfAnIncludedWorldPointsAtTheBoat) {
  TempDir dir;
  dir.write("base.yaml", R"(format: flotilla-scenario/1
world:
  water: [[0, 0], [100, 0], [100, 100], [0, 100]]
)");
  EXPECT_EQ(load_errors(dir,
                        "format: flotilla-scenario/1\ninclude: base.yaml\nboats:\n"
                        "  - {name: a, model: boat.urdf, position: [150, 50]}\n"),
            dir.file("s.yaml") +
                ":4:43: error: boat 'a' starts on land: (150, 50) is outside the water area\n"
                "  hint: move it onto the water; the nearest shore is 50 m away");
}

TEST(Include, MissingIncludedFile) {
  TempDir dir;
  EXPECT_EQ(load_errors(dir, "format: flotilla-scenario/1\ninclude: nowhere.yaml\n"),
            dir.file("s.yaml") +
                ":2:10: error: cannot read included file 'nowhere.yaml'\n"
                "  hint: resolved to '" +
                dir.file("nowhere.yaml") + "'; include paths are relative to the including file\n" +
                dir.file("s.yaml") + ":1:1: error: scenario is missing the key 'world'\n" +
                dir.file("s.yaml") + ":1:1: error: scenario is missing the key 'boats'");
}

TEST(Include, CycleIsAnError) {
  TempDir dir;
  dir.write("a.yaml", "format: flotilla-scenario/1\ninclude: b.yaml\n");
  dir.write("b.yaml", "format: flotilla-scenario/1\ninclude: a.yaml\n");
  const std::string errors = load_errors(dir, "format: flotilla-scenario/1\ninclude: a.yaml\n");
  EXPECT_EQ(errors,
            dir.file("b.yaml") + ":2:10: error: include cycle: " + dir.file("a.yaml") + " -> " +
                dir.file("b.yaml") + " -> " + dir.file("a.yaml") +
                "\n  hint: a file may not include itself, directly or through other files\n" +
                dir.file("s.yaml") + ":1:1: error: scenario is missing the key 'world'\n" +
                dir.file("s.yaml") + ":1:1: error: scenario is missing the key 'boats'");
}

TEST(Include, SelfIncludeIsACycle) {
  TempDir dir;
  const std::string errors = load_errors(dir, "format: flotilla-scenario/1\ninclude: s.yaml\n");
  EXPECT_TRUE(errors.starts_with(dir.file("s.yaml") + ":2:10: error: include cycle: " +
                                 dir.file("s.yaml") + " -> " + dir.file("s.yaml")))
      << errors;
}

TEST(Include, SyntaxErrorInAnIncludedFileHasItsLocation) {
  TempDir dir;
  dir.write("bad.yaml", "format: flotilla-scenario/1\nworld: [1, 2\n");
  const std::string errors = load_errors(dir, "format: flotilla-scenario/1\ninclude: bad.yaml\n");
  EXPECT_TRUE(errors.starts_with(dir.file("bad.yaml") + ":3:1: error: invalid YAML:")) << errors;
}

TEST(Include, IncludedFileNeedsTheFormatKey) {
  TempDir dir;
  dir.write("w.yaml", "world:\n  water: [[0, 0], [100, 0], [100, 100], [0, 100]]\n");
  EXPECT_EQ(load_errors(dir, "format: flotilla-scenario/1\ninclude: w.yaml\n" +
                                 std::string(testing::kOneBoat)),
            dir.file("w.yaml") +
                ":1:1: error: scenario file is missing the key 'format'\n"
                "  hint: start the file with 'format: flotilla-scenario/1'");
}

}  // namespace
}  // namespace flotilla::world

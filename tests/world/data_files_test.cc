// The shipped worlds load cleanly (no errors, no warnings) and contain what the issue asks for.
// They name the real boat model; while it is not in the tree yet these tests skip with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/core/file_io.h"
#include "engine/world/scenario_loader.h"
#include "tests/support/builtin_files.h"
#include "tests/support/source_paths.h"
#include "tests/world/scenario_test_util.h"

namespace flotilla::world {
namespace {

const std::string kWorlds = test_support::source_dir() + "/worlds/";
const std::string kModel = test_support::source_dir() + "/models/airboat/airboat.urdf";

ScenarioSpec load_clean(const std::string& name) {
  const ScenarioSpec s = load_scenario(kWorlds + name);
  for (const Diagnostic& d : s.warnings) ADD_FAILURE() << d.format();
  return s;
}

#define SKIP_WITHOUT_MODEL() \
  if (!file_exists(kModel)) GTEST_SKIP() << "boat model " << kModel << " not present yet"

TEST(DataFiles, LakeIsTheDefaultScenario) {
  SKIP_WITHOUT_MODEL();
  const ScenarioSpec s = load_clean("lake.yaml");
  const WorldSpec& w = s.world;
  EXPECT_GE(w.water.points.size(), 10u);
  EXPECT_GE(w.islands.size(), 1u);
  ASSERT_TRUE(std::holds_alternative<UniformCurrent>(w.current.field));
  const double speed = std::get<UniformCurrent>(w.current.field).velocity_mps.norm();
  EXPECT_GE(speed, 0.05);
  EXPECT_LE(speed, 0.1);
  EXPECT_GE(w.recharge_stations.size(), 1u);
  EXPECT_GE(w.assembly_points.size(), 1u);
  ASSERT_TRUE(w.base_station.has_value());
  EXPECT_GT(w.base_station->radio_range_m, 0.0);
  ASSERT_GE(w.areas.size(), 1u);
  EXPECT_EQ(w.areas[0].kind, "dangerous");
  EXPECT_EQ(w.locations.size(), 30u);
  ASSERT_EQ(s.boats.size(), 3u);
  for (const BoatSpec& b : s.boats) EXPECT_EQ(b.model_path, kModel);
  EXPECT_FALSE(s.commands.empty());
  EXPECT_GE(s.sim.duration_s, 300.0);
}

TEST(DataFiles, LakeAlsoLoadsAsABuiltinPath) {
  SKIP_WITHOUT_MODEL();
  // The CLI embeds worlds/ and models/ as builtin: files; simulate that with the real contents.
  test_support::register_source_file("worlds/lake.yaml");
  test_support::register_source_file("models/airboat/airboat.urdf");
  const ScenarioSpec s = load_scenario("builtin:worlds/lake.yaml");
  EXPECT_EQ(s.boats[0].model_path, "builtin:models/airboat/airboat.urdf");
}

TEST(DataFiles, RiverHasAChannelCurrent) {
  SKIP_WITHOUT_MODEL();
  const ScenarioSpec s = load_clean("river.yaml");
  const auto* r = std::get_if<RiverCurrent>(&s.world.current.field);
  ASSERT_NE(r, nullptr);
  EXPECT_NEAR((r->to_m - r->from_m).norm(), 400.0, 50.0);
  EXPECT_GE(s.boats.size(), 2u);
}

TEST(DataFiles, BayHasAGriddedCurrent) {
  SKIP_WITHOUT_MODEL();
  const ScenarioSpec s = load_clean("bay.yaml");
  const auto* g = std::get_if<GridCurrent>(&s.world.current.field);
  ASSERT_NE(g, nullptr);
  EXPECT_GE(g->nx, 10);
  EXPECT_GE(g->ny, 10);
  EXPECT_TRUE(s.world.current.variation.has_value());
}

TEST(DataFiles, WindyLakeOverridesTheDefault) {
  SKIP_WITHOUT_MODEL();
  const ScenarioSpec lake = load_clean("lake.yaml");
  const ScenarioSpec windy = load_clean("lake_windy.yaml");
  EXPECT_GT(windy.world.wind.mean_velocity_mps.norm(), lake.world.wind.mean_velocity_mps.norm());
  EXPECT_EQ(windy.world.locations.size(), 30u);
  EXPECT_EQ(windy.boats.size(), lake.boats.size());
  EXPECT_NE(windy.sim.seed, lake.sim.seed);
}

}  // namespace
}  // namespace flotilla::world

namespace flotilla::world {
namespace {

// The yaml blocks of docs/world-format.md, in order.
std::vector<std::string> doc_yaml_blocks() {
  const auto doc = read_file(test_support::source_dir() + "/docs/world-format.md");
  std::vector<std::string> blocks;
  if (!doc) return blocks;
  std::size_t pos = 0;
  while ((pos = doc->find("```yaml\n", pos)) != std::string::npos) {
    pos += 8;
    const std::size_t end = doc->find("```", pos);
    if (end == std::string::npos) break;
    blocks.push_back(doc->substr(pos, end - pos));
    pos = end + 3;
  }
  return blocks;
}

TEST(DocsExample, CompleteExampleAndItsOverrideLoad) {
  const auto blocks = doc_yaml_blocks();
  ASSERT_EQ(blocks.size(), 2u) << "docs/world-format.md should hold the example and its override";
  testing::TempDir dir;
  dir.write("models/airboat/airboat.urdf", "placeholder");
  const ScenarioSpec s = load_scenario(dir.write("worlds/pond-survey.yaml", blocks[0]));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front().format();
  EXPECT_EQ(s.boats.size(), 2u);
  EXPECT_EQ(s.world.locations.size(), 3u);
  EXPECT_EQ(s.commands.size(), 4u);
  const ScenarioSpec w = load_scenario(dir.write("worlds/pond-windy.yaml", blocks[1]));
  EXPECT_EQ(w.world.wind.mean_velocity_mps, Vec2(6, 0));
  EXPECT_DOUBLE_EQ(w.world.wind.gust_stddev_mps, 0.5);
  EXPECT_EQ(w.sim.seed, 43u);
}

}  // namespace
}  // namespace flotilla::world

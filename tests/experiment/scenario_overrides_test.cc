// `--set key.path=value` overrides: applied above the scenario's own layers, strict, and located
// at the override (`--set:N:COL`).
#include "engine/world/scenario_overrides.h"

#include <gtest/gtest.h>

#include "engine/mission/mission_loader.h"
#include "tests/support/source_paths.h"

namespace flotilla::world {
namespace {

const std::string kScenario = test_support::source_dir() + "/tests/experiment/data/small_lake.yaml";

mission::MissionScenario load_with(const std::vector<std::string>& assignments) {
  ScenarioOverrides o;
  for (const std::string& a : assignments) o.add_assignment(a);
  return mission::load_mission_scenario(kScenario, std::nullopt, o);
}

// The formatted errors of loading with `assignments` ("" when it loads).
std::string errors_with(const std::vector<std::string>& assignments) {
  try {
    (void)load_with(assignments);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioOverrides, ReplaceScenarioAndMissionSettings) {
  const auto plain = load_with({});
  EXPECT_EQ(plain.mission->execution, mission::ExecutionModel::kInterrupt);
  const auto s =
      load_with({"mission.execution=standard", "sim.duration_s=123",
                 "mission.plan=" + test_support::source_dir() + "/plans/clv_standard.yaml"});
  EXPECT_EQ(s.mission->execution, mission::ExecutionModel::kStandard);
  EXPECT_DOUBLE_EQ(s.scenario.sim.duration_s, 123.0);
  // Mappings merge: the override keeps the file's other sim settings.
  EXPECT_EQ(s.scenario.sim.fidelity, Fidelity::kPlanar);
}

TEST(ScenarioOverrides, TheLaterOverrideWins) {
  const auto s = load_with({"sim.duration_s=100", "sim.duration_s=200"});
  EXPECT_DOUBLE_EQ(s.scenario.sim.duration_s, 200.0);
}

TEST(ScenarioOverrides, UnknownKeysPointAtTheOverride) {
  const std::string e = errors_with({"sim.duration_s=100", "mission.exection=standard"});
  EXPECT_NE(e.find("--set:2:9: error: unknown key 'exection'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'execution'?"), std::string::npos) << e;
}

TEST(ScenarioOverrides, BadValuesPointAtTheValue) {
  const std::string e = errors_with({"sim.duration_s=-5"});
  EXPECT_NE(e.find("--set:1:16: error: sim.duration_s must be > 0"), std::string::npos) << e;
  const std::string choice = errors_with({"mission.execution=sometimes"});
  EXPECT_NE(choice.find("--set:1:19: error: "), std::string::npos) << choice;
  EXPECT_NE(choice.find("'sometimes'"), std::string::npos) << choice;
}

TEST(ScenarioOverrides, SyntaxErrorsAreLocated) {
  EXPECT_NE(errors_with({"mission.execution"})
                .find("--set:1:1: error: an override is key.path=value, got 'mission.execution'"),
            std::string::npos);
  EXPECT_NE(errors_with({"sim.duration_s=1", "mission..plan=x"})
                .find("--set:2:9: error: empty key in the override path 'mission..plan'"),
            std::string::npos);
  EXPECT_NE(errors_with({"boats.0.position=[1, 2]"})
                .find("--set:1:7: error: list elements cannot be overridden one by one"),
            std::string::npos);
  EXPECT_NE(errors_with({"include=other.yaml"}).find("--set:1:1: error: 'include' cannot be"),
            std::string::npos);
  const std::string yaml = errors_with({"mission.locations=[1, 2"});
  EXPECT_NE(yaml.find("--set:1:"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("is not valid YAML"), std::string::npos) << yaml;
}

TEST(ScenarioOverrides, NullRemovesAKey) {
  // Without its alarm the mission has no general alarm.
  const auto s = load_with({"mission.incidents.general_alarm="});
  EXPECT_EQ(s.mission->alarms.count, 0);
  EXPECT_EQ(load_with({}).mission->alarms.count, 1);
}

TEST(ScenarioOverrides, DescribeListsThemInOrder) {
  ScenarioOverrides o;
  o.add_assignment("a.b=1");
  o.add_assignment("c=[1, 2]");
  EXPECT_EQ(o.describe(), "a.b=1; c=[1, 2]");
}

}  // namespace
}  // namespace flotilla::world

// Errors of a scenario's `mission:` section: each reported as `path:line:col: error: ...` with a
// non-zero exit in the CLI, never a crash. One test per message.
#include <gtest/gtest.h>

#include "engine/core/diagnostics.h"
#include "engine/mission/mission_loader.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::mission {
namespace {

const std::string kRoot = test_support::source_dir();

class MissionLoaderError : public ::testing::Test {
 protected:
  // Lines 1-9: a square lake with an assembly point, a dock and an area, one boat; the mission
  // section starts on line 10 (`mission:`), its first key on line 11.
  std::string errors(const std::string& mission) const {
    const std::string text =
        "format: flotilla-scenario/1\n"
        "world:\n"
        "  water: [[0, 0], [200, 0], [200, 200], [0, 200]]\n"
        "  assembly_points: [{name: gather, position: [100, 100]}]\n"
        "  recharge_stations: [{name: dock, position: [10, 10]}]\n"
        "  areas: [{name: reeds, kind: dangerous, polygon: [[50, 50], [80, 50], [80, 80]]}]\n"
        "  locations: [[30, 30], [150, 150]]\n"
        "boats: [{name: a, model: " +
        kRoot +
        "/models/airboat/airboat.urdf, position: [20, 20]}]\n"
        "sim: {fidelity: planar}\n"
        "mission:\n" +
        mission;
    dir_.write("s.yaml", text);
    try {
      load_mission_scenario(path_);
    } catch (const LoadError& e) {
      return e.what();
    }
    return "";
  }
  std::string at(int line, int col) const {
    return path_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: ";
  }
  std::string plan() const { return "  plan: " + kRoot + "/plans/clv_interrupts.yaml\n"; }

  test_support::TempDir dir_{"flotilla-mission-err"};
  std::string path_ = dir_.file("s.yaml");
};

TEST_F(MissionLoaderError, ValidMissionLoads) {
  EXPECT_EQ(errors(plan()), "");
}

TEST_F(MissionLoaderError, MissingPlan) {
  const std::string e = errors("  execution: interrupt\n");
  EXPECT_NE(e.find(at(11, 3) + "mission is missing the key 'plan'"), std::string::npos) << e;
}

TEST_F(MissionLoaderError, PlanFileNotFound) {
  const std::string e = errors("  plan: nowhere.yaml\n");
  EXPECT_NE(e.find(at(11, 9) + "mission.plan: plan file 'nowhere.yaml' not found"),
            std::string::npos)
      << e;
}

TEST_F(MissionLoaderError, UnknownExecutionModel) {
  const std::string e = errors(plan() + "  execution: interupt\n");
  EXPECT_NE(e.find(at(12, 14) + "mission.execution: unknown execution model 'interupt'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("interrupt"), std::string::npos);
}

TEST_F(MissionLoaderError, UnknownLocationName) {
  const std::string e = errors(plan() + "  locations: [L1, L7]\n");
  EXPECT_NE(e.find(at(12, 19) + "mission.locations: unknown location 'L7'"), std::string::npos)
      << e;
}

TEST_F(MissionLoaderError, TooManyRandomLocations) {
  const std::string e = errors(plan() + "  locations: {random: 500, min_spacing_m: 40}\n");
  EXPECT_NE(e.find(at(12, 23) + "mission.locations: location generator: cannot place 500 "
                                "locations at least 40 m apart"),
            std::string::npos)
      << e;
}

TEST_F(MissionLoaderError, UnknownJoiningBoat) {
  const std::string e = errors(plan() + "  join: [{boat: b, time_s: 5}]\n");
  EXPECT_NE(e.find(at(12, 17) + "mission.join: unknown boat 'b'"), std::string::npos) << e;
}

TEST_F(MissionLoaderError, UnknownDangerousArea) {
  const std::string e =
      errors(plan() + "  incidents:\n    dangerous_area: {area: weeds, boats_inside: 2}\n");
  EXPECT_NE(e.find(at(13, 28) + "mission.incidents.dangerous_area: unknown area 'weeds'"),
            std::string::npos)
      << e;
}

TEST_F(MissionLoaderError, DangerousAreaNeedsTwoBoats) {
  const std::string e =
      errors(plan() + "  incidents:\n    dangerous_area: {area: reeds, boats_inside: 1}\n");
  EXPECT_NE(e.find("mission.incidents.dangerous_area.boats_inside must be >= 2"), std::string::npos)
      << e;
}

TEST_F(MissionLoaderError, DangerousAreaCountIsACount) {
  const std::string e = errors(
      plan() + "  incidents:\n    dangerous_area: {area: reeds, boats_inside: 2, count: -1}\n");
  EXPECT_NE(e.find(at(13, 59) + "mission.incidents.dangerous_area.count"), std::string::npos) << e;
}

TEST_F(MissionLoaderError, UnknownRechargeStation) {
  const std::string e = errors(plan() + "  incidents:\n    battery_pullout: {station: pier}\n");
  EXPECT_NE(e.find("mission.incidents.battery_pullout: unknown recharge station 'pier'"),
            std::string::npos)
      << e;
}

TEST_F(MissionLoaderError, StationOnLand) {
  const std::string e = errors(plan() + "  station: {point: [300, 300]}\n");
  EXPECT_NE(e.find("mission.station: point (300, 300) is not on the water"), std::string::npos)
      << e;
}

TEST_F(MissionLoaderError, UnknownKey) {
  const std::string e = errors(plan() + "  operater: {}\n");
  EXPECT_NE(e.find(at(12, 3) + "unknown key 'operater' in mission"), std::string::npos) << e;
}

TEST_F(MissionLoaderError, PlanErrorsArePlanFileErrors) {
  dir_.write("bad.yaml", "flotilla_plan: 1\nname: bad\nplaces: []\n");
  const std::string e = errors("  plan: bad.yaml\n");
  EXPECT_NE(e.find(dir_.file("bad.yaml") + ":"), std::string::npos) << e;
}

TEST_F(MissionLoaderError, AlarmCountMustBeAWholeNumber) {
  const std::string e = errors(plan() + "  incidents:\n    general_alarm: {count: 2.5}\n");
  EXPECT_NE(
      e.find(at(13, 28) + "mission.incidents.general_alarm.count must be an integer, got '2.5'"),
      std::string::npos)
      << e;
}

TEST_F(MissionLoaderError, AlarmCountHasAnUpperBound) {
  const std::string e = errors(plan() + "  incidents:\n    general_alarm: {count: 1e300}\n");
  EXPECT_NE(
      e.find(at(13, 28) + "mission.incidents.general_alarm.count must be an integer, got '1e300'"),
      std::string::npos)
      << e;
  const std::string big = errors(plan() + "  incidents:\n    general_alarm: {count: 20000}\n");
  EXPECT_NE(big.find(at(13, 28) +
                     "mission.incidents.general_alarm.count must be between 0 and 10000, got "
                     "20000"),
            std::string::npos)
      << big;
}

TEST_F(MissionLoaderError, BoatsInsideMustBeAWholeNumber) {
  const std::string e =
      errors(plan() + "  incidents:\n    dangerous_area: {area: reeds, boats_inside: 2.5}\n");
  EXPECT_NE(e.find(at(13, 49) +
                   "mission.incidents.dangerous_area.boats_inside must be an integer, got '2.5'"),
            std::string::npos)
      << e;
}

TEST_F(MissionLoaderError, ClickWeightsAreBoundedIntegers) {
  const std::string e = errors(plan() +
                               "  operator: {clicks_per_point: 1.5, clicks_per_boat: -1, "
                               "clicks_per_button: 1e12}\n");
  EXPECT_NE(e.find(at(12, 32) + "mission.operator.clicks_per_point must be an integer, got '1.5'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(at(12, 54) + "mission.operator.clicks_per_boat must be between 0 and 10000, "
                                "got -1"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("mission.operator.clicks_per_button must be an integer, got '1e12'"),
            std::string::npos)
      << e;
}

TEST_F(MissionLoaderError, RandomLocationCountIsABoundedInteger) {
  const std::string e = errors(plan() + "  locations: {random: 0}\n");
  EXPECT_NE(e.find(at(12, 23) + "mission.locations.random must be between 1 and 10000, got 0"),
            std::string::npos)
      << e;
}

TEST_F(MissionLoaderError, TimesHaveTheLongestRunAsUpperBound) {
  const std::string e = errors(plan() + "  join: [{boat: a, time_s: 1e300}]\n");
  EXPECT_NE(e.find(at(12, 28) + "mission.join entry.time_s must be <= 1e+07, got 1e+300\n"
                                "  hint: runs are at most 1e+07 s (about 115 days) long"),
            std::string::npos)
      << e;
  const std::string r = errors(plan() + "  operator: {reaction_delay_s: 1e300}\n");
  EXPECT_NE(r.find("mission.operator.reaction_delay_s must be <= 1e+07, got 1e+300"),
            std::string::npos)
      << r;
  const std::string w =
      errors(plan() + "  incidents:\n    general_alarm: {count: 1, window_s: [0, 1e300]}\n");
  EXPECT_NE(w.find("mission.incidents.general_alarm.window_s must be [start, end] with 0 <= "
                   "start < end <= 1e+07"),
            std::string::npos)
      << w;
}

TEST_F(MissionLoaderError, UnknownBidListsTheChoices) {
  const std::string e = errors(plan() + "  allocation: {bid: zzzzzzzzzzzzzz}\n");
  EXPECT_NE(e.find(at(12, 21) + "mission.allocation.bid: unknown bid 'zzzzzzzzzzzzzz'\n"
                                "  hint: one of: cost_increase, total_cost"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace flotilla::mission

// Errors of a scenario's `mission:` section: each reported as `path:line:col: error: ...` with a
// non-zero exit in the CLI, never a crash. One test per message.
#include <gtest/gtest.h>

#include "engine/core/diagnostics.h"
#include "engine/mission/mission_loader.h"
#include "tests/support/temp_dir.h"

namespace flotilla::mission {
namespace {

const std::string kRoot = std::string(FLOTILLA_SOURCE_DIR);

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

}  // namespace
}  // namespace flotilla::mission

// The mission keys of the chapter 5 experiments (battery overrides, progress windows, fixed-count
// pull-outs, hold radius): what they load to, and each error as `path:line:col: error: ...`.
#include <gtest/gtest.h>

#include "engine/core/diagnostics.h"
#include "engine/mission/mission_loader.h"
#include "engine/mission/scenario_run.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::mission {
namespace {

const std::string kRoot = test_support::source_dir();

class MissionKeys : public ::testing::Test {
 protected:
  // Lines 1-9: a square lake with an assembly point, a dock and two boats; the mission section
  // starts on line 10, its first key (the plan) on line 11, the text given on line 12.
  std::string text(const std::string& mission) const {
    const std::string model = kRoot + "/models/airboat/airboat.urdf";
    return "format: flotilla-scenario/1\n"
           "world:\n"
           "  water: [[0, 0], [200, 0], [200, 200], [0, 200]]\n"
           "  assembly_points: [{name: gather, position: [100, 100]}]\n"
           "  recharge_stations: [{name: dock, position: [10, 10]}]\n"
           "  locations: [[30, 30], [150, 150]]\n"
           "boats: [{name: a, model: " +
           model + ", position: [20, 20]},\n        {name: b, model: " + model +
           ", position: [40, 20]}]\n"
           "sim: {fidelity: planar, duration_s: 10}\n"
           "mission:\n"
           "  plan: " +
           kRoot + "/plans/clv_interrupts.yaml\n" + mission;
  }
  std::string errors(const std::string& mission) {
    dir_.write("s.yaml", text(mission));
    try {
      load_mission_scenario(path_);
    } catch (const LoadError& e) {
      return e.what();
    }
    return "";
  }
  MissionSpec load(const std::string& mission) {
    dir_.write("s.yaml", text(mission));
    return load_mission_scenario(path_).mission.value();
  }
  std::string at(int line, int col) const {
    return path_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: ";
  }

  test_support::TempDir dir_{"flotilla-mission-keys"};
  std::string path_ = dir_.file("s.yaml");
};

TEST_F(MissionKeys, BatteryOverridesReachTheBoatsBatteries) {
  dir_.write("s.yaml", text("  battery: {capacity: 200, units_per_m: 0.5, critical_fraction: 0.4,\n"
                            "            boats: {b: {capacity: 80}}}\n"));
  ScenarioRun run(path_);
  const model::BatteryParams& a = run.simulation().battery(0).params();
  const model::BatteryParams& b = run.simulation().battery(1).params();
  EXPECT_EQ(a.capacity, 200.0);
  EXPECT_EQ(a.units_per_m, 0.5);
  EXPECT_EQ(a.critical_fraction, 0.4);
  EXPECT_EQ(a.low_fraction, 0.4) << "the low level rises with a critical level above it";
  EXPECT_EQ(b.capacity, 80.0) << "per boat over the mission's";
  EXPECT_EQ(b.units_per_m, 0.5);
  EXPECT_EQ(run.simulation().battery(1).level(), 80.0);
}

TEST_F(MissionKeys, BatteryErrorsAreLocated) {
  const std::string e = errors("  battery: {capacity: -1, noise: 1, critical_fraction: 2}\n");
  EXPECT_NE(e.find(at(12, 23) + "mission.battery.capacity must be > 0, got -1"), std::string::npos)
      << e;
  EXPECT_NE(e.find("mission.battery.noise must be"), std::string::npos) << e;
  EXPECT_NE(e.find("mission.battery.critical_fraction must be in [0, 1], got 2"), std::string::npos)
      << e;
  const std::string k = errors("  battery: {capacty: 10}\n");
  EXPECT_NE(k.find(at(12, 13) + "unknown key 'capacty' in mission.battery"), std::string::npos)
      << k;
  const std::string boat = errors("  battery: {boats: {zulu: {capacity: 10}}}\n");
  EXPECT_NE(boat.find(at(12, 21) + "unknown key 'zulu' in mission.battery.boats"),
            std::string::npos)
      << boat;
  const std::string order = errors("  battery: {low_fraction: 0.2, critical_fraction: 0.3}\n");
  EXPECT_NE(order.find(at(12, 51) + "mission.battery.critical_fraction (0.3) must not exceed "
                                    "mission.battery.low_fraction (0.2)"),
            std::string::npos)
      << order;
}

TEST_F(MissionKeys, ProgressWindowsAndFixedCountPulloutsLoad) {
  const MissionSpec m = load(
      "  hold_radius_m: 7\n"
      "  incidents:\n"
      "    general_alarm: {count: 3, duration_s: 30, at_progress: [0.1, 0.6]}\n"
      "    battery_pullout: {count: 5, window_s: [50, 400], swap_time_s: 10}\n");
  EXPECT_EQ(m.hold_radius_m, 7.0);
  EXPECT_TRUE(m.alarms.at_progress);
  EXPECT_EQ(m.alarms.window_start_s, 0.1);
  EXPECT_EQ(m.alarms.window_end_s, 0.6);
  EXPECT_EQ(m.pullout.count, 5);
  EXPECT_FALSE(m.pullout.at_progress);
  EXPECT_EQ(m.pullout.window_start, 50.0);
  EXPECT_EQ(m.pullout.window_end, 400.0);
  EXPECT_FALSE(m.recharge_plan_path.empty()) << "a nested pull-out runs the recharge plan";
}

TEST_F(MissionKeys, WindowErrorsAreLocated) {
  const std::string both = errors(
      "  incidents:\n    general_alarm: {count: 1, window_s: [1, 2], at_progress: [0.1, 0.2]}\n");
  EXPECT_NE(both.find(at(13, 62) + "mission.incidents.general_alarm: give window_s or "
                                   "at_progress, not both"),
            std::string::npos)
      << both;
  const std::string late =
      errors("  incidents:\n    general_alarm: {count: 1, at_progress: [0.5, 1]}\n");
  EXPECT_NE(late.find(at(13, 44) + "mission.incidents.general_alarm.at_progress must be [start, "
                                   "end] with 0 <= start < end <= 0.95"),
            std::string::npos)
      << late;
  const std::string no_window = errors("  incidents:\n    battery_pullout: {count: 2}\n");
  EXPECT_NE(no_window.find(at(13, 30) + "mission.incidents.battery_pullout.count needs window_s "
                                        "or at_progress"),
            std::string::npos)
      << no_window;
  const std::string no_count = errors("  incidents:\n    battery_pullout: {window_s: [10, 20]}\n");
  EXPECT_NE(no_count.find(at(13, 22) + "mission.incidents.battery_pullout: a window needs count"),
            std::string::npos)
      << no_count;
  const std::string radius = errors("  hold_radius_m: 0\n");
  EXPECT_NE(radius.find(at(12, 18) + "mission.hold_radius_m must be > 0, got 0"), std::string::npos)
      << radius;
}

}  // namespace
}  // namespace flotilla::mission

// The load-time battery reserve check (engine/mission/battery_reserve.h): the reserve's worst-case
// range, the farthest water from a station, and the located warning a run gets when the reserve at
// the critical level does not cover the way to a station with the dock-trip margin.
#include "engine/mission/battery_reserve.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/mission/scenario_run.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::mission {
namespace {

const std::string kRoot = test_support::source_dir();

// A square lake 200 m a side with one dock in its south-west corner and two boats; `mission` from
// line 10 on (the plan is line 10).
std::string scenario(const std::string& mission) {
  const std::string model = kRoot + "/models/airboat/airboat.urdf";
  std::string text =
      "format: flotilla-scenario/1\n"                              // 1
      "world:\n"                                                   // 2
      "  water: [[0, 0], [200, 0], [200, 200], [0, 200]]\n"        // 3
      "  recharge_stations: [{name: dock, position: [20, 20]}]\n"  // 4
      "  locations: [[30, 30], [150, 150]]\n"                      // 5
      "boats: [{name: a, model: ";                                 // 6
  text += model;
  text += ", position: [30, 20]},\n        {name: b, model: ";  // 7
  text += model;
  text += ", position: [50, 20]}]\n";
  text += "sim: {fidelity: planar, duration_s: 10}\n";  // 8
  text += "mission:\n";                                 // 9
  text += "  plan: ";                                   // 10
  text += kRoot;
  text += "/plans/clv_interrupts.yaml\n";
  text += mission;
  return text;
}

std::vector<std::string> warnings_of(test_support::TempDir& dir, const std::string& mission) {
  const std::string path = dir.write("s.yaml", scenario(mission));
  ScenarioRun run(path);
  std::vector<std::string> out;
  for (const Diagnostic& d : run.scenario().scenario.warnings) {
    std::string text = d.format();
    const std::string prefix = dir.path() + "/";
    if (text.rfind(prefix, 0) == 0) text.erase(0, prefix.size());
    out.push_back(text);
  }
  return out;
}

TEST(BatteryReserve, RangeIsTheThesisLawAtItsWorstDraw) {
  model::BatteryParams b;
  b.capacity = 350.0;
  b.units_per_m = 1.0;
  b.critical_fraction = 0.4;
  b.noise = 0.1;
  EXPECT_DOUBLE_EQ(reserve_range_m(b), 140.0 / 1.1);
  b.units_per_m = 0.0;
  EXPECT_TRUE(std::isinf(reserve_range_m(b)));
}

TEST(BatteryReserve, FarthestWaterIsTheCornerAcrossFromTheDock) {
  world::WorldSpec w;
  w.water.points = {{0, 0}, {200, 0}, {200, 200}, {0, 200}};
  w.recharge_stations.push_back({"dock", {20, 20}, {}});
  const planning::PathPlanner planner(w, planning::PlannerOptions{12.0});
  const FarthestWater far = farthest_from_stations(planner, w, {}, 10.0);
  EXPECT_EQ(far.station, "dock");
  // The free grid point nearest the far corner: (185, 185), 12 m clearance.
  EXPECT_NEAR(far.point.x(), 185.0, 1e-9);
  EXPECT_NEAR(far.point.y(), 185.0, 1e-9);
  EXPECT_NEAR(far.path_m, std::hypot(165.0, 165.0), 1e-6);
  // Only the named station counts when one is given; an unknown one gives nothing.
  EXPECT_EQ(farthest_from_stations(planner, w, {}, 10.0, "elsewhere").path_m, 0.0);
}

TEST(BatteryReserve, AReserveShortOfTheFarthestWayWarnsAtTheCriticalLevel) {
  test_support::TempDir dir("flotilla-reserve");
  const auto w = warnings_of(dir,
                             "  battery: {capacity: 100, units_per_m: 1, critical_fraction: 0.5,\n"
                             "            low_fraction: 0.6}\n"
                             "  incidents: {battery_pullout: {swap_time_s: 10}}\n");
  ASSERT_EQ(w.size(), 1U);  // both boats have the same battery: one warning
  EXPECT_EQ(w[0].rfind("s.yaml:11:63: warning: battery reserve of boat 'a': at the critical level "
                       "(50% of 100 units) it covers at least 45 m, but the farthest free water, "
                       "(185, 185), is 233 m by path from its nearest station (dock): a boat "
                       "going critical there runs flat on the way",
                       0),
            0U)
      << w[0];
  EXPECT_NE(w[0].find("hint: raise critical_fraction"), std::string::npos) << w[0];
}

TEST(BatteryReserve, AReserveWithoutTheDockTripMarginWarnsAtTheBoatsOwnSetting) {
  test_support::TempDir dir("flotilla-reserve");
  // Reserve 300 / 1.1 = 273 m: more than the 233 m way, less than 1.5 x 233 = 350 m.
  const auto w = warnings_of(dir,
                             "  battery:\n"
                             "    capacity: 1000\n"
                             "    units_per_m: 1\n"
                             "    critical_fraction: 0.5\n"
                             "    low_fraction: 0.6\n"
                             "    boats: {b: {critical_fraction: 0.3}}\n"
                             "  incidents: {battery_pullout: {swap_time_s: 10}}\n");
  ASSERT_EQ(w.size(), 1U) << "boat a's 455 m reserve covers the margin";
  EXPECT_EQ(w[0].rfind("s.yaml:16:36: warning: battery reserve of boat 'b': at the critical level "
                       "(30% of 1000 units) it covers at least 273 m, but the farthest free water, "
                       "(185, 185), is 233 m by path from its nearest station (dock), and boats "
                       "travel up to 1.5x the planned way (350 m)",
                       0),
            0U)
      << w[0];
}

TEST(BatteryReserve, NoWarningWithoutBatteryDrivenPullouts) {
  test_support::TempDir dir("flotilla-reserve");
  const std::string small = "  battery: {capacity: 100, units_per_m: 1, critical_fraction: 0.5}\n";
  EXPECT_TRUE(warnings_of(dir, small).empty()) << "no battery_pullout: nobody is pulled out";
  EXPECT_TRUE(warnings_of(dir, small +
                                   "  incidents: {battery_pullout: {count: 1, at_progress: [0.1, "
                                   "0.5], swap_time_s: 10}}\n")
                  .empty())
      << "a fixed count of pull-outs does not wait for the critical level";
}

TEST(BatteryReserve, TheTable51ScenariosReachADockFromEverywhere) {
  for (const char* name : {"pullout_b3.yaml", "pullout_b5.yaml"}) {
    ScenarioRun run(kRoot + "/experiments/scenarios/" + name);
    std::string found;
    for (const Diagnostic& d : run.scenario().scenario.warnings) found += d.format() + "\n";
    EXPECT_TRUE(found.empty()) << name << ":\n" << found;
  }
}

}  // namespace
}  // namespace flotilla::mission

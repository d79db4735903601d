// What the proxies observe and post to the plans: SignalLow beyond the base station's radio range,
// ProxyEnteredArea / ProxyLeftArea for the world's named areas, BatteryLow / BatteryCritical from
// the battery model (all as plan-runtime `received` records in the trace).
#include <gtest/gtest.h>

#include <map>

#include "engine/core/geometry.h"
#include "tests/mission/mission_test_util.h"

namespace flotilla::mission {
namespace {

using testing::data_path;
using testing::MissionRecorder;

int received(const MissionRecorder& rec, const std::string& cls, const std::string& boat) {
  int n = 0;
  for (const auto& r : rec.of<sim::SpnRuntimeRecord>()) {
    const std::string& j = r.record.json;
    if (j.find("\"kind\":\"received\"") == std::string::npos) continue;
    if (j.find("\"class\":\"" + cls + "\"") == std::string::npos) continue;
    if (j.find("\"" + boat + "\"") != std::string::npos) ++n;
  }
  return n;
}

TEST(MissionObservations, RadioRangeAreasAndBattery) {
  ScenarioRun run(data_path("lake_pullout.yaml"));
  MissionRecorder rec;
  run.add_observer(&rec);
  sim::Simulation& sim = run.simulation();
  const world::WorldSpec& w = sim.scenario().world;
  ASSERT_TRUE(w.base_station.has_value());
  // Ground truth from the boats' positions at the control ticks.
  std::vector<char> was_out(static_cast<std::size_t>(sim.boat_count()), 0);
  std::vector<int> went_out(static_cast<std::size_t>(sim.boat_count()), 0);
  std::vector<int> entries(static_cast<std::size_t>(sim.boat_count()), 0);
  std::vector<char> was_in(static_cast<std::size_t>(sim.boat_count()), 0);
  std::map<std::pair<std::string, std::string>, int> battery;  // (boat, kind) -> sim events
  while (!run.finished()) {
    if (sim.tick() % sim.control_divisor() == 0) {
      for (int b = 0; b < sim.boat_count(); ++b) {
        const auto i = static_cast<std::size_t>(b);
        const Vec2 p = sim.kinematics(b).position_m.head<2>();
        const bool out = (p - w.base_station->position_m).norm() > w.base_station->radio_range_m;
        went_out[i] += out && !was_out[i] ? 1 : 0;
        was_out[i] = out ? 1 : 0;
        const bool in = contains(w.areas.front().polygon, p);
        entries[i] += in && !was_in[i] ? 1 : 0;
        was_in[i] = in ? 1 : 0;
      }
    }
    run.step();
    for (const sim::SimEvent& e : sim.last_events()) {
      if (e.kind == sim::SimEventKind::kBatteryLow ||
          e.kind == sim::SimEventKind::kBatteryCritical) {
        ++battery[{sim.boat_name(e.boat), sim::to_string(e.kind)}];
      }
    }
  }
  int out_total = 0, in_total = 0;
  for (int b = 0; b < sim.boat_count(); ++b) {
    const auto i = static_cast<std::size_t>(b);
    EXPECT_EQ(received(rec, "SignalLow", sim.boat_name(b)), went_out[i]) << sim.boat_name(b);
    EXPECT_EQ(received(rec, "ProxyEnteredArea", sim.boat_name(b)), entries[i]) << sim.boat_name(b);
    out_total += went_out[i];
    in_total += entries[i];
  }
  EXPECT_GT(out_total, 0) << "charlie starts beyond the radio range";
  EXPECT_GT(in_total, 0) << "someone should cross the shallows";
  // Every battery threshold the model reported reached the plan (bravo starts below its low
  // level, so it reports only the critical one).
  EXPECT_EQ(battery[std::make_pair(std::string("bravo"), std::string("BatteryCritical"))], 1);
  for (const auto& [key, n] : battery) {
    EXPECT_EQ(received(rec, key.second, key.first), n) << key.first << " " << key.second;
  }
}

}  // namespace
}  // namespace flotilla::mission

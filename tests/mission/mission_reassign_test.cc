// The reassignment strategy (thesis 5.4.2, Table 5.4): when a boat leaves to recharge, the
// locations it still had go to the boats that stay, and when it is back everything left is shared
// by all. With interrupts the plan does it (clv_interrupts_reassign); without, the operator aborts
// and restarts the plan twice, which costs more clicks.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/mission/mission_test_util.h"

namespace flotilla::mission {
namespace {

using testing::data_path;
using testing::MissionRecorder;

struct Outcome {
  MissionStats stats;
  std::vector<int> visit_counts;
  // The allocation made while bravo was away: its boats, and how many locations it shared out,
  // against how many were still unvisited then.
  std::set<std::string> away_boats;
  int away_allocated = -1;
  int unvisited_then = -1;
  int low_after_return = 0;  // locations bravo visited after its swap
};

Outcome run_reassign(const std::string& file) {
  ScenarioRun run(data_path(file));
  MissionRecorder rec;
  run.add_observer(&rec);
  MissionRun& mission = *run.mission();
  double t_trigger = -1.0, t_back = -1.0;
  Outcome out;
  while (!run.finished()) {
    const std::size_t seen = rec.records.size();
    run.step();
    for (std::size_t k = seen; k < rec.records.size(); ++k) {
      const sim::MissionRecord& r = rec.records[k];
      const auto* begin = r.get_if<sim::IncidentBegin>();
      if (begin && begin->incident == sim::IncidentKind::kBatteryPullout && t_trigger < 0.0) {
        t_trigger = r.time_s;
      }
      const auto* end = r.get_if<sim::IncidentEnd>();
      if (end && end->incident == sim::IncidentKind::kBatteryPullout && t_back < 0.0) {
        t_back = r.time_s;
      }
      const auto* spn = r.get_if<sim::SpnRuntimeRecord>();
      if (!spn || t_trigger < 0.0 || t_back >= 0.0 || out.away_allocated >= 0) continue;
      const auto j = nlohmann::json::parse(spn->json);
      if (j.value("kind", "") != "received" || j.value("class", "") != "AllocationResponse") {
        continue;
      }
      out.away_allocated = 0;
      for (const auto& [boat, points] : j.at("fields").at("assignment").items()) {
        out.away_boats.insert(boat);
        out.away_allocated += static_cast<int>(points.size());
      }
      out.unvisited_then = static_cast<int>(mission.unvisited_locations().size());
    }
  }
  out.stats = mission.stats();
  out.visit_counts = mission.visit_counts();
  for (const auto& r : rec.of<sim::LocationVisited>()) {
    if (r.record.boat == "bravo" && t_back > 0.0 && r.time_s > t_back) ++out.low_after_return;
  }
  return out;
}

TEST(MissionReassign, OthersTakeOverTheLowBoatsLocations) {
  const Outcome i = run_reassign("lake_reassign_interrupt.yaml");
  const Outcome s = run_reassign("lake_reassign_standard.yaml");
  for (const Outcome* o : {&i, &s}) {
    ASSERT_TRUE(o->stats.plan_completed) << o->stats.execution;
    EXPECT_EQ(o->stats.recharges, 1) << o->stats.execution;
    for (int c : o->visit_counts) EXPECT_EQ(c, 1) << o->stats.execution;
    // While bravo was away, everything still to visit went to the two others.
    EXPECT_EQ(o->away_boats, (std::set<std::string>{"alpha", "charlie"})) << o->stats.execution;
    EXPECT_EQ(o->away_allocated, o->unvisited_then) << o->stats.execution;
    EXPECT_GT(o->away_allocated, 0) << o->stats.execution;
    EXPECT_GT(o->low_after_return, 0) << o->stats.execution << ": bravo gets work again";
  }
  EXPECT_EQ(i.stats.plan_starts, 1);
  EXPECT_EQ(s.stats.plan_starts, 3);  // the start, without bravo, with bravo again
  EXPECT_GT(s.stats.operator_clicks, i.stats.operator_clicks);
}

}  // namespace
}  // namespace flotilla::mission

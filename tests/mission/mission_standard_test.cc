// Issue 4, test 4: the standard execution model (clv_standard: abort, resolve, restart) with the
// same incidents as the interrupt version also visits every location, with more operator clicks
// on the same seed (thesis Table 5.1).
#include <gtest/gtest.h>

#include "tests/mission/mission_test_util.h"

namespace flotilla::mission {
namespace {

using testing::data_path;

TEST(MissionStandard, VisitsEveryLocationWithMoreClicksThanInterrupts) {
  ScenarioRun interrupt(data_path("lake_incidents.yaml"));
  interrupt.run_to_end();
  ScenarioRun standard(data_path("lake_incidents_standard.yaml"));
  standard.run_to_end();
  const MissionStats si = interrupt.mission()->stats();
  const MissionStats ss = standard.mission()->stats();
  ASSERT_TRUE(si.plan_completed);
  ASSERT_TRUE(ss.plan_completed) << "standard run ended at " << standard.simulation().time_s();
  EXPECT_EQ(si.execution, "interrupt");
  EXPECT_EQ(ss.execution, "standard");

  // Same seed, same locations; every one visited in both.
  EXPECT_EQ(si.locations, ss.locations);
  EXPECT_EQ(ss.locations_visited, ss.locations);
  EXPECT_EQ(si.locations_visited, si.locations);
  for (int c : standard.mission()->visit_counts()) EXPECT_GE(c, 1);

  // Both handled an alarm and a pull-out; the standard model aborted the plan and started it again
  // (once per incident, or once for both when the second came while the plan was down).
  EXPECT_EQ(si.alarms, 1);
  EXPECT_EQ(ss.alarms, 1);
  EXPECT_GE(si.recharges, 1);
  EXPECT_GE(ss.recharges, 1);
  EXPECT_EQ(si.plan_starts, 1);
  EXPECT_GE(ss.plan_starts, 2);
  EXPECT_GT(ss.operator_clicks, si.operator_clicks);
  EXPECT_GT(ss.clicks_by_action.at("abort_plan"), 0);
  EXPECT_EQ(si.clicks_by_action.count("abort_plan"), 0u);
}

}  // namespace
}  // namespace flotilla::mission

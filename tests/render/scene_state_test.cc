// What a frame shows from the trace's records up to t: locations visited, incidents, operator
// clicks, plan status and marking, boats' mission states; unknown kinds and later records ignored.
#include "render/scene_state.h"

#include <gtest/gtest.h>

#include "tests/render/render_fixtures.h"

namespace flotilla::render {
namespace {

TEST(SceneState, LocationsAreVisitedByTheBoatThatReachedThem) {
  const sim::Trace t = testing::small_trace();
  EXPECT_EQ(make_scene_state(t, 3.9, 10).location_visitor, (std::vector<int>{-1, -1, -1, -1}));
  EXPECT_EQ(make_scene_state(t, 4.0, 10).location_visitor, (std::vector<int>{0, -1, -1, -1}));
  EXPECT_EQ(make_scene_state(t, 12.5, 10).location_visitor, (std::vector<int>{0, -1, -1, 1}));
}

TEST(SceneState, IncidentsOperatorClicksAndPlans) {
  const sim::Trace t = testing::small_trace();
  const SceneState early = make_scene_state(t, 1.0, 10);
  EXPECT_TRUE(early.mission);
  EXPECT_EQ(early.operator_clicks, 0);
  EXPECT_TRUE(early.plans.empty());
  const SceneState s = make_scene_state(t, 10.0, 10);
  EXPECT_EQ(s.incidents, (std::vector<std::string>{"battery_pullout blue"}));
  EXPECT_EQ(s.operator_clicks, 5);
  EXPECT_EQ(s.last_operator_action, "trigger_interrupt:recharge blue");
  ASSERT_EQ(s.plans.size(), 1u);
  EXPECT_EQ(s.plans[0], (std::pair<std::string, std::string>{"survey", "running"}));
  EXPECT_EQ(s.plan_places, (std::vector<std::pair<std::string, int>>{{"survey/visiting", 1},
                                                                     {"survey/recharge", 1}}));
  EXPECT_EQ(s.boats[0].state_text, "visiting");
  EXPECT_EQ(s.boats[1].state_text, "recharging");
  EXPECT_TRUE(make_scene_state(t, 14.0, 10).incidents.empty());
}

TEST(SceneState, WithoutMissionRecordsTheModeIsShown) {
  sim::Trace t = testing::small_trace();
  t.mission.clear();
  const SceneState s = make_scene_state(t, 10.0, 10);
  EXPECT_FALSE(s.mission);
  EXPECT_EQ(s.boats[0].state_text, "path");
  EXPECT_EQ(s.boats[1].state_text, "goto");
}

TEST(SceneState, BoatsAreInterpolatedAndTrailsReachBack) {
  const sim::Trace t = testing::small_trace();
  const SceneState s = make_scene_state(t, 10.5, 4.0);
  EXPECT_NEAR(s.boats[0].state.x_m, 20 + 3.0 * 10.5, 1e-9);
  EXPECT_EQ(s.boats[0].trail_begin, 7u);  // the sample at 7 s is the first within 4 s
  EXPECT_EQ(s.boats[0].trail_end, 11u);   // samples up to 10 s
}

TEST(SceneState, BoatColoursAreDistinct) {
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < i; ++j) {
      const Rgba a = boat_colour(i), b = boat_colour(j);
      const float d = std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
      EXPECT_GT(d, 0.02f) << i << " and " << j;
    }
  }
}

}  // namespace
}  // namespace flotilla::render

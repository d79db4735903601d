// What a frame shows from the trace's records up to t: locations visited, incidents, operator
// clicks, plan status and marking, boats' mission states; unknown kinds and later records ignored.
#include "render/scene_state.h"

#include <gtest/gtest.h>

#include <algorithm>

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

TEST(SceneState, HelpQueueLineCountsWaitingServedBalkedAndFailed) {
  sim::Trace t = testing::small_trace();
  EXPECT_EQ(make_scene_state(t, 10.0, 10).help_queue, "") << "no help records: no line";
  auto add = [&t](double time_s, sim::MissionPayload p) {
    t.mission.push_back(sim::MissionRecord{0, time_s, std::move(p)});
    std::stable_sort(t.mission.begin(), t.mission.end(),
                     [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  };
  add(2.0, sim::HelpJoined{{"blue", "battery_recharge", 1}, 1});
  add(2.0, sim::HelpJoined{{"red", "losing_connection", 2}, 2});
  add(3.0, sim::HelpBalked{{"red", "dangerous_area", 3}});
  add(3.0, sim::HelpFailed{{"red", "dangerous_area", 3}, "sampled"});
  add(5.0, sim::HelpServed{{"blue", "battery_recharge", 1}, 0.0, 3.0});
  EXPECT_EQ(make_scene_state(t, 2.5, 10).help_queue,
            "help queue: 2 waiting (blue battery_recharge, red losing_connection), 0 served, 0 "
            "balked, 0 failed");
  EXPECT_EQ(make_scene_state(t, 6.0, 10).help_queue,
            "help queue: 1 waiting (red losing_connection), 1 served, 1 balked, 1 failed");
}

TEST(SceneState, WithoutMissionRecordsTheModeIsShown) {
  sim::Trace t = testing::small_trace();
  t.mission.clear();
  const SceneState s = make_scene_state(t, 10.0, 10);
  EXPECT_FALSE(s.mission);
  EXPECT_EQ(s.boats[0].state_text, "path");
  EXPECT_EQ(s.boats[1].state_text, "goto");
}

TEST(SceneState, ACapsizedOrGroundedBoatIsShownOutOfTheRun) {
  sim::Trace t = testing::small_trace();
  t.events.emplace_back(60, 6.0, 1, sim::SimEventKind::kCapsized);
  t.events.emplace_back(110, 11.0, 0, sim::SimEventKind::kGrounded, sim::Grounding{"shore", 2.0});
  std::stable_sort(t.events.begin(), t.events.end(),
                   [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  const SceneState before = make_scene_state(t, 5.9, 10);
  EXPECT_NE(before.boats[1].state_text, "capsized");
  EXPECT_TRUE(before.incidents.empty());
  const SceneState s = make_scene_state(t, 12.0, 10);
  EXPECT_EQ(s.boats[0].state_text, "aground") << "over the mission state";
  EXPECT_EQ(s.boats[1].state_text, "capsized");
  EXPECT_EQ(s.incidents,
            (std::vector<std::string>{"battery_pullout blue", "capsized blue", "aground red"}));
  t.mission.clear();  // without a mission too
  EXPECT_EQ(make_scene_state(t, 6.0, 10).boats[1].state_text, "capsized");
}

TEST(SceneState, BoatsAreInterpolatedAndTrailsReachBack) {
  const sim::Trace t = testing::small_trace();
  const SceneState s = make_scene_state(t, 10.5, 4.0);
  EXPECT_NEAR(s.boats[0].state.x_m, 20 + 3.0 * 10.5, 1e-9);
  EXPECT_EQ(s.boats[0].trail_begin, 7u);  // the sample at 7 s is the first within 4 s
  EXPECT_EQ(s.boats[0].trail_end, 11u);   // samples up to 10 s
}

// Everything a frame shows of the mission records, as text (to compare two states).
std::string describe(const SceneState& s) {
  std::string out = "mission=" + std::to_string(s.mission) +
                    " clicks=" + std::to_string(s.operator_clicks) +
                    " last=" + s.last_operator_action;
  for (int v : s.location_visitor) out += " v" + std::to_string(v);
  for (const auto& i : s.incidents) out += " [" + i + "]";
  for (const auto& [plan, status] : s.plans) out += " " + plan + ":" + status;
  for (const auto& [place, n] : s.plan_places) out += " " + place + "=" + std::to_string(n);
  for (const BoatView& b : s.boats) out += " " + b.name + ":" + b.state_text;
  return out;
}

std::size_t records_up_to(const sim::Trace& t, double time_s) {
  std::size_t n = 0;
  for (const auto& m : t.mission) n += m.time_s <= time_s ? 1 : 0;
  return n;
}

TEST(SceneStateCursor, EveryFrameEqualsAScanFromTheStart) {
  const sim::Trace t = testing::small_trace();
  SceneStateCursor cursor;
  for (double time = 0.0; time <= 20.0; time += 0.25) {
    EXPECT_EQ(describe(cursor.at(t, time, 10)), describe(make_scene_state(t, time, 10))) << time;
  }
  // A seek back starts again.
  EXPECT_EQ(describe(cursor.at(t, 5.0, 10)), describe(make_scene_state(t, 5.0, 10)));
  EXPECT_EQ(cursor.records_applied(), records_up_to(t, 5.0));
}

TEST(SceneStateCursor, AppliesEachRecordOnce) {
  const sim::Trace t = testing::small_trace();
  SceneStateCursor cursor;
  cursor.at(t, 6.0, 10);
  EXPECT_EQ(cursor.records_applied(), records_up_to(t, 6.0));
  EXPECT_LT(cursor.records_applied(), t.mission.size());
  cursor.at(t, 6.0, 10);  // the same frame again: nothing new
  EXPECT_EQ(cursor.records_applied(), records_up_to(t, 6.0));
  cursor.at(t, 12.0, 10);
  EXPECT_EQ(cursor.records_applied(), records_up_to(t, 12.0));
}

TEST(SceneStateCursor, FollowsAGrowingTraceAndNoticesAnotherOne) {
  const sim::Trace full = testing::small_trace();
  sim::Trace live = full;
  live.mission.resize(records_up_to(full, 8.0));  // a live run at 8 s
  SceneStateCursor cursor;
  cursor.at(live, 8.0, 10);
  for (std::size_t k = live.mission.size(); k < full.mission.size(); ++k) {
    live.mission.push_back(full.mission[k]);  // the run goes on
  }
  EXPECT_EQ(describe(cursor.at(live, 14.0, 10)), describe(make_scene_state(full, 14.0, 10)));
  // The records it has applied changed under it (another trace in the same object): it starts
  // again instead of mixing the two.
  live.mission.front().payload = sim::LocationsAnnounced{9};
  live.mission[records_up_to(full, 14.0) - 1].payload =
      sim::OperatorAction{sim::OperatorActionKind::kAbortPlan, "", "", 100};
  EXPECT_EQ(describe(cursor.at(live, 14.0, 10)), describe(make_scene_state(live, 14.0, 10)));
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

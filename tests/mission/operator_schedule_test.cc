// The general alarms' schedule: drawn from the scenario's seed (its own derived stream), sorted,
// inside the window, each starting at least gap_s after the previous one ended.
#include <gtest/gtest.h>

#include "engine/mission/simulated_operator.h"

namespace flotilla::mission {
namespace {

TEST(AlarmSchedule, SeededSortedAndSpaced) {
  GeneralAlarmSpec spec;
  spec.count = 5;
  spec.duration_s = 30.0;
  spec.gap_s = 15.0;
  spec.window_start_s = 100.0;
  spec.window_end_s = 200.0;
  const auto a = schedule_alarms(spec, 42);
  ASSERT_EQ(a.size(), 5u);
  EXPECT_GE(a.front().start_s, 100.0);
  EXPECT_LE(a.front().start_s, 200.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_DOUBLE_EQ(a[i].end_s - a[i].start_s, 30.0);
    if (i > 0) {
      EXPECT_GE(a[i].start_s, a[i - 1].end_s + 15.0 - 1e-9);
    }
  }
  const auto again = schedule_alarms(spec, 42);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].start_s, again[i].start_s);
  const auto other = schedule_alarms(spec, 43);
  EXPECT_NE(a.front().start_s, other.front().start_s);
}

TEST(AlarmSchedule, NoAlarms) {
  EXPECT_TRUE(schedule_alarms(GeneralAlarmSpec{}, 1).empty());
}

}  // namespace
}  // namespace flotilla::mission

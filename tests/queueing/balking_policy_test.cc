// Balking rules: the dynamic-threshold table of spec 2.6 exactly, Naor's rule and the thesis'
// eq. 3.6 form, per-type thresholds and b_n joining frequencies.
#include "engine/queueing/balking_policy.h"

#include <gtest/gtest.h>

namespace flotilla::queueing {
namespace {

TEST(DynamicThreshold, MatchesTheSpecTableForAlpha10Beta3) {
  const DynamicThreshold dt(10.0, 3.0, 0.27);
  const int expected[3][6] = {{0, 1, 2, 3, 4, 4}, {0, 0, 1, 1, 1, 2}, {0, 0, 0, 0, 0, 1}};
  const double p_fail[3] = {0.9, 0.4, 0.2};
  for (int t = 0; t < 3; ++t) {
    for (int k = 1; k <= 6; ++k) {
      EXPECT_EQ(dt.threshold(p_fail[t], k), expected[t][k - 1]) << "type " << t << " k " << k;
    }
  }
}

TEST(DynamicThreshold, JoinsExactlyUpToTheThreshold) {
  DynamicThreshold dt(10.0, 3.0, 0.27);
  Observation o;
  o.p_fail = 0.9;
  o.tasks_left = 4;  // threshold 3
  o.queue_length = 3;
  EXPECT_TRUE(dt.join(o));
  o.queue_length = 4;
  EXPECT_FALSE(dt.join(o));
}

TEST(DynamicThreshold, BetaTimesKDecreasesWithTasks) {
  const DynamicThreshold dt(10.0, 3.0, 0.27, ThresholdCost::kBetaTimesK);
  EXPECT_GE(dt.threshold(0.9, 1), dt.threshold(0.9, 6));
  EXPECT_EQ(dt.threshold(0.9, 1), 0);  // 10 * 0.9 * 0.27 / 3 = 0.81
}

TEST(NaorThreshold, NaorsRuleCountsTheJoinersOwnService) {
  NaorThreshold naor(20.0, 1.0, 0.27);          // nu_s = 5.4: join iff n < 5
  NaorThreshold thesis(20.0, 1.0, 0.27, true);  // join iff n <= 5.4
  Observation o;
  o.queue_length = 4;
  EXPECT_TRUE(naor.join(o));
  o.queue_length = 5;
  EXPECT_FALSE(naor.join(o));
  EXPECT_TRUE(thesis.join(o));
  o.queue_length = 6;
  EXPECT_FALSE(thesis.join(o));
}

TEST(TypeThresholds, JoinsPerType) {
  TypeThresholds p({1000, 1, 0});
  Observation o;
  o.queue_length = 1;
  o.type = 0;
  EXPECT_TRUE(p.join(o));
  o.type = 1;
  EXPECT_TRUE(p.join(o));
  o.type = 2;
  EXPECT_FALSE(p.join(o));
  o.type = 3;  // unknown type never joins
  EXPECT_FALSE(p.join(o));
}

TEST(JoinProbabilities, JoinFrequencyMatchesBn) {
  JoinProbabilities p({1.0, 0.25}, RngStream(7));
  Observation o;
  o.queue_length = 0;
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(p.join(o));
  o.queue_length = 9;  // the last entry repeats
  int joined = 0;
  const int n = 400'000;
  for (int i = 0; i < n; ++i) joined += p.join(o) ? 1 : 0;
  // 99.9 % band of a binomial(400000, 0.25): +-3.29 * sqrt(p (1 - p) / n) = 0.0023
  EXPECT_NEAR(static_cast<double>(joined) / n, 0.25, 0.0023);
}

}  // namespace
}  // namespace flotilla::queueing

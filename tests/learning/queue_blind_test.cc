// The policy with the queue observable only in training (thesis 7.2): calibration counts OQ's
// joins per local state, the blind agent ignores N_q, and with the queue always seen it is OQ.
#include "engine/queueing/learners/queue_blind.h"

#include <gtest/gtest.h>

#include "engine/queueing/learners/balking_training.h"

namespace flotilla::queueing {
namespace {

// OQ tables whose greedy action is join iff N_q <= `max_queue` (every type and task count).
std::vector<learning::QTable> threshold_tables(const LearnerConfig& oq, const TeamConfig& team,
                                               int max_queue) {
  BalkingLearner shape(oq, team, 1);
  std::vector<learning::QTable> tables = shape.tables();
  const int cap = oq.queue_cap + 1;
  for (learning::QTable& t : tables) {
    for (std::uint64_t key = 0; key < t.dense_states(); ++key) {
      const int n_q = static_cast<int>(key % static_cast<std::uint64_t>(cap));
      t.row(key)[0] = n_q <= max_queue ? 1.0 : -1.0;  // join
      t.row(key)[1] = 0.0;                            // balk
    }
  }
  return tables;
}

TEST(QueueBlind, CalibrationCountsTheJoinsOfOqPerLocalState) {
  const LearnerConfig oq = default_learner_config(LearnMethod::kOq);
  TeamConfig team;
  team.events_per_episode = 20;
  const QueueBlindModel always =
      calibrate_queue_blind(oq, team, threshold_tables(oq, team, 99), 200, 3);
  const QueueBlindModel never =
      calibrate_queue_blind(oq, team, threshold_tables(oq, team, -1), 200, 3);
  const QueueBlindModel some =
      calibrate_queue_blind(oq, team, threshold_tables(oq, team, 0), 200, 3);
  ASSERT_EQ(always.p_join.size(), 5U);
  ASSERT_EQ(always.p_join[0].size(), 18U);  // 3 types x 6 tasks
  int seen = 0, strictly_between = 0;
  for (std::size_t b = 0; b < 5; ++b) {
    for (std::size_t s = 0; s < 18; ++s) {
      EXPECT_EQ(always.p_join[b][s], 1.0);
      // A state never met joins (p = 1); one met under always-balk has p = 0.
      EXPECT_TRUE(never.p_join[b][s] == 0.0 || never.p_join[b][s] == 1.0);
      if (never.p_join[b][s] == 0.0) ++seen;
      if (some.p_join[b][s] > 0.0 && some.p_join[b][s] < 1.0) ++strictly_between;
    }
  }
  EXPECT_GT(seen, 40);  // most of the 90 local states occur in 200 episodes
  // Join only on an empty queue: a state met at several queue lengths joins sometimes.
  EXPECT_GT(strictly_between, 20);
  EXPECT_THROW(calibrate_queue_blind(default_learner_config(LearnMethod::kUq), team, {}, 10, 1),
               std::invalid_argument);
}

TEST(QueueBlind, TheBlindAgentIgnoresTheQueueAndTheSeeingOneIsOq) {
  const LearnerConfig oq = default_learner_config(LearnMethod::kOq);
  TeamConfig team;
  team.events_per_episode = 20;
  QueueBlindModel m = calibrate_queue_blind(oq, team, threshold_tables(oq, team, 0), 50, 3);
  for (auto& boat : m.p_join) {
    for (std::size_t s = 0; s < boat.size(); ++s) boat[s] = s % 2 == 0 ? 1.0 : 0.0;
  }
  QueueBlindAgent blind(m, team, 7, 0.0);
  Observation o;
  o.boat = 2;
  o.type = 1;
  o.tasks_left = 3;  // local index 1 * 6 + 2 = 8: p = 1
  for (int n = 0; n < 8; ++n) {
    o.queue_length = n;
    EXPECT_TRUE(blind.join(o)) << n;
  }
  o.tasks_left = 4;  // index 9: p = 0
  for (int n = 0; n < 8; ++n) {
    o.queue_length = n;
    EXPECT_FALSE(blind.join(o)) << n;
  }
  // With the queue always seen it decides as the greedy OQ learner: the same test run.
  QueueBlindAgent seeing(m, team, 11, 1.0);
  BalkingLearner greedy(oq, team, 11);
  greedy.set_tables(m.tables);
  greedy.set_training(false);
  const RunMetrics a = test_run(seeing, team, 11, RewardKind::kTimeCost, {});
  const RunMetrics b = test_run(greedy, team, 11, RewardKind::kTimeCost, {});
  EXPECT_EQ(a.total_wait_s, b.total_wait_s);
  EXPECT_EQ(a.balk_pct, b.balk_pct);
  EXPECT_GT(a.balk_pct, 0.0);
}

}  // namespace
}  // namespace flotilla::queueing

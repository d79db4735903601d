// The balking learners: same seed same tables, the reward functions' values (spec 2.7-2.8), the
// literal 6.2.2 reward's property that Join always wins myopically, and that training improves
// the OQ team reward over the untrained (always-join) start.
#include "engine/queueing/learners/balking_learner.h"

#include <gtest/gtest.h>

#include "engine/queueing/learners/balking_training.h"

namespace flotilla::queueing {
namespace {

TeamConfig team63() {
  TeamConfig t;
  t.events_per_episode = 20;
  return t;
}

TEST(BalkingLearner, SameSeedSameTablesAndCurves) {
  for (const LearnMethod m :
       {LearnMethod::kSingle, LearnMethod::kFullState, LearnMethod::kUq, LearnMethod::kOq}) {
    const LearnerConfig lc = default_learner_config(m);
    const TeamConfig team = m == LearnMethod::kSingle ? TeamConfig{} : team63();
    const TrainingSchedule sched{300, -1, 0.0, {}};
    const TrainingResult a = train_learner(lc, team, sched, 42);
    const TrainingResult b = train_learner(lc, team, sched, 42);
    const TrainingResult c = train_learner(lc, team, sched, 43);
    ASSERT_EQ(a.tables.size(), b.tables.size());
    for (std::size_t i = 0; i < a.tables.size(); ++i) {
      EXPECT_EQ(a.tables[i].content_hash(), b.tables[i].content_hash()) << method_name(m);
    }
    EXPECT_NE(a.tables[0].content_hash(), c.tables[0].content_hash()) << method_name(m);
    ASSERT_EQ(a.curve.size(), 300u);
    EXPECT_EQ(a.curve.back().reward, b.curve.back().reward);
  }
}

TEST(BalkingRewards, TimeCostTableOfTheSpec) {
  RewardParams p;
  Observation o;
  const double join[] = {-3.7037, -7.4074, -11.1111, -14.8148, -18.5185};
  for (int n = 0; n < 5; ++n) {
    o.queue_length = n;
    EXPECT_NEAR(balking_reward(RewardKind::kTimeCost, p, o, true, false), join[n], 1e-4);
    EXPECT_NEAR(balking_reward(RewardKind::kLiteral, p, o, true, false), -join[n], 1e-4);
    EXPECT_NEAR(balking_reward(RewardKind::kTimeCost, p, o, false, true), -29.6296 + n, 1e-4);
    EXPECT_DOUBLE_EQ(balking_reward(RewardKind::kTimeCost, p, o, false, false), 0.3);
  }
}

TEST(BalkingRewards, TheLiteralSingleLearnerRewardAlwaysFavoursJoinMyopically) {
  RewardParams p;
  for (const double p_fail : {0.9, 0.4, 0.2}) {
    for (int n = 0; n <= 10; ++n) {
      Observation o;
      o.queue_length = n;
      o.p_fail = p_fail;
      const double join = balking_reward(RewardKind::kThesis62, p, o, true, false);
      const double balk =
          p_fail * balking_reward(RewardKind::kThesis62, p, o, false, true) +
          (1.0 - p_fail) * balking_reward(RewardKind::kThesis62, p, o, false, false);
      EXPECT_GT(join, 0.0);
      EXPECT_LT(balk, 0.0);
      EXPECT_DOUBLE_EQ(join, 1.0 / (n + 1.0));
    }
  }
}

TEST(BalkingLearner, SchemasSizeTheirTables) {
  const TeamConfig team = team63();
  const auto oq = learner_schema(default_learner_config(LearnMethod::kOq), team);
  EXPECT_EQ(oq.name, "balking/oq");
  ASSERT_EQ(oq.fields.size(), 3u);
  EXPECT_EQ(oq.fields[0].second * oq.fields[1].second * oq.fields[2].second, 198);
  const auto full = learner_schema(default_learner_config(LearnMethod::kFullState), team);
  ASSERT_EQ(full.fields.size(), 5u);
  EXPECT_EQ(full.fields[0].second, 42);  // 6 statuses x 7 task counts
  BalkingLearner uq(default_learner_config(LearnMethod::kUq), team, 1);
  ASSERT_EQ(uq.tables().size(), 5u);
  EXPECT_EQ(uq.tables()[0].dense_states(), 18u);
}

TEST(BalkingLearner, OqTrainingBeatsItsUntrainedStart) {
  const LearnerConfig lc = default_learner_config(LearnMethod::kOq);
  const TeamConfig team = team63();
  const TrainingResult r = train_learner(lc, team, {3000, -1, 0.0, {}}, 7);
  BalkingLearner trained(lc, team, 7), untrained(lc, team, 7);
  trained.set_tables(r.tables);
  trained.set_training(false);
  untrained.set_training(false);
  double sum_trained = 0.0, sum_untrained = 0.0;
  for (std::uint64_t s = 0; s < 400; ++s) {
    sum_trained += test_run(trained, team, 1000 + s, RewardKind::kTimeCost, {}).team_reward;
    sum_untrained += test_run(untrained, team, 1000 + s, RewardKind::kTimeCost, {}).team_reward;
  }
  EXPECT_GT(sum_trained, sum_untrained);
}

}  // namespace
}  // namespace flotilla::queueing

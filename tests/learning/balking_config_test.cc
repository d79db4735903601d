// The balking settings file: defaults when keys are absent, values read, and every error located
// as path:line:col with its text.
#include "engine/queueing/learners/balking_config.h"

#include <gtest/gtest.h>

#include "engine/core/diagnostics.h"

namespace flotilla::queueing {
namespace {

std::string errors_of(const std::string& text) {
  try {
    load_balking_settings_text(text, "b.yaml");
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

TEST(BalkingConfig, DefaultsAreTheSpecs) {
  const BalkingSettings s = load_balking_settings_text("balking: {}\n", "b.yaml");
  EXPECT_EQ(s.team.boats, 5);
  EXPECT_EQ(s.team.tasks, 30);
  EXPECT_DOUBLE_EQ(s.team.arrival_rate_per_s, 0.25);
  EXPECT_DOUBLE_EQ(s.team.service_rate_per_s, 0.27);
  EXPECT_EQ(s.team.types.size(), 3u);
  EXPECT_DOUBLE_EQ(s.dt_alpha, 10.0);
  EXPECT_DOUBLE_EQ(s.dt_beta, 3.0);
  EXPECT_EQ(s.team.events_per_episode, 0);  // the command's default
}

TEST(BalkingConfig, ReadsEveryKey) {
  const BalkingSettings s = load_balking_settings_text(
      "balking:\n"
      "  team: {boats: 4, tasks: 24}\n"
      "  arrivals: {process: autonomous, rate_per_s: 0.2}\n"
      "  service: {rate_per_s: 0.37}\n"
      "  discipline: sjf\n"
      "  events_per_episode: 25\n"
      "  types: [{name: a, p_fail: 0.5, share: 0.25}, {name: b, p_fail: 0.1, share: 0.75}]\n"
      "  failure: repair\n"
      "  repair_mean_s: 9\n"
      "  policy: {dynamic_threshold: {alpha: 20, beta: 4, cost: beta_times_k}}\n"
      "  learning: {alpha: 0.2, gamma: 0.8, epsilon: 0.05, episodes: 300, queue_cap: 6,\n"
      "             reward: literal, target: post_action}\n",
      "b.yaml");
  EXPECT_EQ(s.team.boats, 4);
  EXPECT_EQ(s.team.arrivals, ArrivalProcess::kAutonomous);
  EXPECT_DOUBLE_EQ(s.team.service_rate_per_s, 0.37);
  EXPECT_EQ(s.team.discipline, Discipline::kSjf);
  EXPECT_EQ(s.team.events_per_episode, 25);
  ASSERT_EQ(s.team.types.size(), 2u);
  EXPECT_DOUBLE_EQ(s.team.types[1].share, 0.75);
  EXPECT_EQ(s.team.failure, FailureMode::kRepair);
  EXPECT_DOUBLE_EQ(s.team.repair_mean_s, 9.0);
  EXPECT_EQ(s.dt_cost, ThresholdCost::kBetaTimesK);
  EXPECT_EQ(s.reward, RewardKind::kLiteral);
  EXPECT_EQ(s.target, UpdateTarget::kPostAction);
  const LearnerConfig lc = learner_config(s, LearnMethod::kOq);
  EXPECT_DOUBLE_EQ(lc.rates.alpha, 0.2);
  EXPECT_EQ(lc.queue_cap, 6);
}

TEST(BalkingConfig, ErrorsAreLocated) {
  EXPECT_EQ(errors_of("balking:\n  service: {rate_per_s: -1}\n"),
            "b.yaml:2:25: error: balking.service.rate_per_s must be > 0, got -1");
  EXPECT_EQ(errors_of("balking:\n  disciplin: fifo\n"),
            "b.yaml:2:3: error: unknown key 'disciplin' in balking\n  hint: did you mean "
            "'discipline'?");
  EXPECT_EQ(errors_of("balking:\n  discipline: lifo\n"),
            "b.yaml:2:15: error: balking.discipline: unknown discipline 'lifo'\n  hint: did you "
            "mean 'fifo'?");
  EXPECT_EQ(errors_of("balking:\n  types: [{name: a, p_fail: 0.5, share: 0.5}]\n"),
            "b.yaml:2:10: error: balking.types: the shares sum to 0.5, not 1");
  EXPECT_EQ(errors_of("balking:\n  types: [{name: a, share: 1}]\n"),
            "b.yaml:2:11: error: balking.types[]: missing key 'p_fail'");
  EXPECT_EQ(errors_of("balking:\n  learning: {epsilon: 2}\n"),
            "b.yaml:2:23: error: balking.learning.epsilon must be in [0, 1], got 2");
  EXPECT_EQ(errors_of("other: 1\n"),
            "b.yaml:1:1: error: file is missing the key 'balking'\nb.yaml:1:1: error: unknown key "
            "'other' in file\n  hint: allowed keys: balking");
}

}  // namespace
}  // namespace flotilla::queueing

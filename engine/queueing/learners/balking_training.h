// Training runs with learning curves (Figs. 6.1-6.5: a rate or type-mix switch at an episode) and
// test runs of any agent on fresh seeds (Tables 6.2-6.3, Figs. 6.6-6.16).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/queueing/learners/balking_learner.h"
#include "engine/queueing/team_model.h"

namespace flotilla::queueing {

struct TrainingSchedule {
  int episodes = 5000;
  int switch_at = -1;                  // episode index of the switch; -1: none
  double service_rate_after = 0.0;     // > 0: mu from switch_at (the rewards follow it)
  std::vector<double> type_mix_after;  // not empty: the type shares from switch_at
};

struct CurvePoint {
  int episode = 0;
  double reward = 0.0;  // the learner's episode reward (team reward but for the single learner)
  double balk_pct = 0.0, fail_pct = 0.0;
  double idle_s = 0.0;  // total wait (sojourn) of the episode
};

struct TrainingResult {
  std::vector<CurvePoint> curve;
  std::vector<learning::QTable> tables;
};

// Trains `lc` on the team model `team` (for the single learner, the learner's failure is
// absorbing: its episode ends, spec 2.7). Streams under derive_seed(seed, "train").
TrainingResult train_learner(const LearnerConfig& lc, const TeamConfig& team,
                             const TrainingSchedule& schedule, std::uint64_t seed);

struct RunMetrics {
  int requests = 0;
  double total_wait_s = 0.0;
  double balk_pct = 0.0, fail_pct = 0.0;
  double team_reward = 0.0;  // under `reward`: the sum of every boat's rewards of the run
  int leaves = 0;            // requests withdrawn (agents that offer the Leave action)
};

// One test run (one episode of team.events_per_episode events) of `agent`, the environment's
// streams under `seed` (so agents compared on one seed see the same events). The team reward is
// priced with `reward` / `params` whatever the agent.
RunMetrics test_run(TeamAgent& agent, const TeamConfig& team, std::uint64_t seed, RewardKind reward,
                    const RewardParams& params);

}  // namespace flotilla::queueing

// The learners of thesis 6.2.2 and 6.3 as agents of the team model: the single learner (boat 0
// learns on <N_q, N_tasks, E_j>, the others use eq. 6.1), FullState (one table over the joint
// state of every boat, keyed), LocalState-UQ (<E_j, N_tasks> per boat) and LocalState-OQ
// (<E_j, N_tasks, N_q> per boat). The Q-update target is the learner's next decision state
// (`kNextDecision`, a semi-MDP over its own decisions) or the reward alone (`kPostAction`, the
// ablation); docs/balking.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/learning/q_learning.h"
#include "engine/learning/q_table.h"
#include "engine/learning/q_table_file.h"
#include "engine/queueing/balking_policy.h"
#include "engine/queueing/learners/balking_rewards.h"
#include "engine/queueing/team_model.h"

namespace flotilla::queueing {

enum class LearnMethod { kSingle, kFullState, kUq, kOq };
enum class UpdateTarget { kNextDecision, kPostAction };

std::string method_name(LearnMethod m);  // "single", "fullstate", "uq", "oq"

struct LearnerConfig {
  LearnMethod method = LearnMethod::kOq;
  RewardKind reward = RewardKind::kTimeCost;
  UpdateTarget target = UpdateTarget::kNextDecision;
  learning::LearningRates rates;  // alpha 0.1, gamma 0.9
  double epsilon = 0.1;
  int queue_cap = 10;  // N_q above this reads as the cap
  RewardParams reward_params;
  // The other boats of the single learner: eq. 6.1.
  double dt_alpha = 10.0, dt_beta = 3.0;
  ThresholdCost dt_cost = ThresholdCost::kBetaOverK;
};

// The learner's defaults for a method (the single learner: thesis62 rewards; the rest: time_cost).
LearnerConfig default_learner_config(LearnMethod m);

// The observation schema of a method under a team config (the Q-table files carry it).
learning::ObservationSchema learner_schema(const LearnerConfig& lc, const TeamConfig& team);
// What a Q-table file must match: the learner and the team config, as key/value text.
learning::ConfigPairs learner_config_pairs(const LearnerConfig& lc, const TeamConfig& team);

class BalkingLearner final : public TeamAgent {
 public:
  BalkingLearner(LearnerConfig config, const TeamConfig& team, std::uint64_t seed);

  // Training explores and updates; testing is greedy and read-only.
  void set_training(bool training) { training_ = training; }
  // Single learner in test: every boat greedy on the learned table (QL-All Boats).
  void set_all_boats_learned(bool all) { all_boats_ = all; }
  // The rates the rewards use (mu_bar, lambda_bar), e.g. after the service rate changes.
  void set_reward_rates(double arrival_rate_per_s, double service_rate_per_s);

  bool join(const Observation& o) override;
  bool outcome(const Observation& o, bool joined, bool failed) override;
  void episode_end() override;

  // The sum of the rewards of the last finished episode: every boat's (the team reward), or the
  // learner's for the single method.
  double episode_reward() const { return last_episode_reward_; }
  const std::vector<learning::QTable>& tables() const { return tables_; }
  void set_tables(std::vector<learning::QTable> tables);
  const LearnerConfig& config() const { return config_; }

 private:
  struct Pending {
    bool active = false;
    std::uint64_t key = 0;
    int action = 0;
    double reward = 0.0;
  };
  bool learns_for(int boat) const;
  std::size_t table_of(int boat) const;
  std::size_t pending_slot(int boat) const;
  std::uint64_t encode(const Observation& o) const;
  void flush(Pending& p, std::size_t table, std::optional<std::uint64_t> next);

  LearnerConfig config_;
  int types_, max_tasks_, boats_;
  std::vector<learning::QTable> tables_;
  std::vector<learning::EpsilonGreedy> explorers_;
  std::vector<Pending> pending_;
  DynamicThreshold others_;
  bool training_ = true;
  bool all_boats_ = false;
  double episode_reward_ = 0.0, last_episode_reward_ = 0.0;
  std::uint64_t deciding_key_ = 0;
  int deciding_action_ = 0;
};

}  // namespace flotilla::queueing

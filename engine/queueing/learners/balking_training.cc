// The training loop and the test run.
#include "engine/queueing/learners/balking_training.h"

#include "engine/core/rng.h"

namespace flotilla::queueing {
namespace {

// Wraps an agent and prices every decision with one reward function (the team reward of a test).
class PricedAgent final : public TeamAgent {
 public:
  PricedAgent(TeamAgent& inner, RewardKind kind, const RewardParams& p)
      : inner_(inner), kind_(kind), params_(p) {}
  bool join(const Observation& o) override { return inner_.join(o); }
  bool outcome(const Observation& o, bool joined, bool failed) override {
    total_ += balking_reward(kind_, params_, o, joined, failed);
    return inner_.outcome(o, joined, failed);
  }
  void episode_end() override { inner_.episode_end(); }
  bool offers_leave() const override { return inner_.offers_leave(); }
  bool leave(const Observation& o, double waited_s) override { return inner_.leave(o, waited_s); }
  void left(const Observation& o, bool failed) override {
    // A boat that leaves is priced as a balk with that outcome (its join was priced already).
    total_ += balking_reward(kind_, params_, o, false, failed);
    inner_.left(o, failed);
  }
  double total() const { return total_; }

 private:
  TeamAgent& inner_;
  RewardKind kind_;
  RewardParams params_;
  double total_ = 0.0;
};

}  // namespace

TrainingResult train_learner(const LearnerConfig& lc, const TeamConfig& team,
                             const TrainingSchedule& schedule, std::uint64_t seed) {
  const std::uint64_t s = derive_seed(seed, "train");
  TeamSim sim(team, s);
  BalkingLearner learner(lc, team, s);
  learner.set_training(true);
  TrainingResult out;
  out.curve.reserve(static_cast<std::size_t>(schedule.episodes));
  for (int e = 0; e < schedule.episodes; ++e) {
    if (e == schedule.switch_at) {
      if (schedule.service_rate_after > 0.0) {
        sim.set_rates(team.arrival_rate_per_s, schedule.service_rate_after);
        learner.set_reward_rates(team.arrival_rate_per_s, schedule.service_rate_after);
      }
      if (!schedule.type_mix_after.empty()) sim.set_type_shares(schedule.type_mix_after);
    }
    const EpisodeStats st = sim.run_episode(learner);
    out.curve.push_back(
        {e, learner.episode_reward(), st.balk_pct(), st.fail_pct(), st.total_wait_s});
  }
  out.tables = learner.tables();
  return out;
}

RunMetrics test_run(TeamAgent& agent, const TeamConfig& team, std::uint64_t seed, RewardKind reward,
                    const RewardParams& params) {
  TeamSim sim(team, seed);
  PricedAgent priced(agent, reward, params);
  const EpisodeStats st = sim.run_episode(priced);
  return {st.requests, st.total_wait_s, st.balk_pct(), st.fail_pct(), priced.total(), st.leaves};
}

}  // namespace flotilla::queueing

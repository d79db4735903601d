// The queue-blind policy: calibration of the join probabilities and the stochastic agent.
#include "engine/queueing/learners/queue_blind.h"

#include <algorithm>
#include <stdexcept>

namespace flotilla::queueing {
namespace {

int max_tasks_of(const TeamConfig& t) {
  return (t.tasks + t.boats - 1) / t.boats;
}

std::size_t local_index(const Observation& o, int max_tasks) {
  const int k = std::clamp(o.tasks_left, 1, max_tasks) - 1;
  return static_cast<std::size_t>(o.type) * static_cast<std::size_t>(max_tasks) +
         static_cast<std::size_t>(k);
}

// Runs the greedy OQ learner and counts, per boat and local state, decisions and joins.
class Counter final : public TeamAgent {
 public:
  Counter(BalkingLearner& oq, int boats, std::size_t states)
      : oq_(oq),
        seen_(static_cast<std::size_t>(boats), std::vector<double>(states, 0.0)),
        joined_(seen_) {}
  bool join(const Observation& o) override {
    const bool j = oq_.join(o);
    const auto b = static_cast<std::size_t>(o.boat);
    const std::size_t s = local_index(o, max_tasks);
    seen_[b][s] += 1.0;
    if (j) joined_[b][s] += 1.0;
    return j;
  }
  std::vector<std::vector<double>> p_join() const {
    std::vector<std::vector<double>> p = seen_;
    for (std::size_t b = 0; b < p.size(); ++b) {
      for (std::size_t s = 0; s < p[b].size(); ++s) {
        p[b][s] = seen_[b][s] > 0.0 ? joined_[b][s] / seen_[b][s] : 1.0;
      }
    }
    return p;
  }
  int max_tasks = 1;

 private:
  BalkingLearner& oq_;
  std::vector<std::vector<double>> seen_, joined_;
};

}  // namespace

QueueBlindModel calibrate_queue_blind(const LearnerConfig& oq, const TeamConfig& team,
                                      std::vector<learning::QTable> tables, int episodes,
                                      std::uint64_t seed) {
  if (oq.method != LearnMethod::kOq) {
    throw std::invalid_argument("the queue-blind policy calibrates LocalState-OQ tables");
  }
  if (episodes < 1) throw std::invalid_argument("calibration needs >= 1 episode");
  const std::uint64_t s = derive_seed(seed, "calibrate");
  BalkingLearner learner(oq, team, s);
  learner.set_tables(tables);
  learner.set_training(false);
  const int k = max_tasks_of(team);
  Counter counter(learner, team.boats, team.types.size() * static_cast<std::size_t>(k));
  counter.max_tasks = k;
  TeamSim sim(team, s);
  for (int e = 0; e < episodes; ++e) sim.run_episode(counter);
  return {oq, std::move(tables), counter.p_join()};
}

QueueBlindAgent::QueueBlindAgent(const QueueBlindModel& model, const TeamConfig& team,
                                 std::uint64_t seed, double p_observed)
    : model_(model),
      oq_(model.oq, team, seed),
      max_tasks_(max_tasks_of(team)),
      p_observed_(p_observed),
      rng_(derive_seed(seed, "balking/blind")) {
  oq_.set_tables(model.tables);
  oq_.set_training(false);
}

bool QueueBlindAgent::join(const Observation& o) {
  // Two draws per decision whatever happens, so the stream's use does not depend on the policy.
  const double u_seen = rng_.uniform01();
  const double u_join = rng_.uniform01();
  if (u_seen < p_observed_) return oq_.join(o);
  const auto b = static_cast<std::size_t>(o.boat);
  return u_join < model_.p_join[b][local_index(o, max_tasks_)];
}

}  // namespace flotilla::queueing

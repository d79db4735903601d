// The Q-learning update and epsilon-greedy choice.
#include "engine/learning/q_learning.h"

namespace flotilla::learning {

void q_update(QTable& q, std::uint64_t state, int action, double reward,
              std::optional<std::uint64_t> next, const LearningRates& rates) {
  const double target = reward + (next ? rates.gamma * q.max_value(*next) : 0.0);
  double* row = q.row(state);
  row[action] += rates.alpha * (target - row[action]);
}

int EpsilonGreedy::choose(const QTable& q, std::uint64_t state) {
  if (rng_.uniform01() < epsilon_) {
    return static_cast<int>(rng_.below(static_cast<std::uint64_t>(q.actions())));
  }
  return q.greedy_action(state);
}

}  // namespace flotilla::learning

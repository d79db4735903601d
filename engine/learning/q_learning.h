// One-step tabular Q-learning (thesis eq. 3.5 / 6.2) and epsilon-greedy action choice with its own
// seeded stream. Epsilon-greedy is the standard one: with probability epsilon a uniformly random
// action, otherwise the greedy one (thesis l. 381 prints it the other way round; docs/balking.md).
#pragma once

#include <cstdint>
#include <optional>

#include "engine/core/rng.h"
#include "engine/learning/q_table.h"

namespace flotilla::learning {

struct LearningRates {
  double alpha = 0.1;  // learning rate
  double gamma = 0.9;  // discount per decision
};

// Q(s,a) += alpha (r + gamma max_a' Q(s',a') - Q(s,a)); without `next` (terminal) the target is r.
void q_update(QTable& q, std::uint64_t state, int action, double reward,
              std::optional<std::uint64_t> next, const LearningRates& rates);

class EpsilonGreedy {
 public:
  EpsilonGreedy(double epsilon, RngStream rng) : epsilon_(epsilon), rng_(rng) {}
  // One uniform draw always (and one more when exploring), so the stream's use is predictable.
  int choose(const QTable& q, std::uint64_t state);
  double epsilon() const { return epsilon_; }

 private:
  double epsilon_;
  RngStream rng_;
};

}  // namespace flotilla::learning

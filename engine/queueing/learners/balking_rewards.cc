// The three reward functions of the balking learners.
#include "engine/queueing/learners/balking_rewards.h"

namespace flotilla::queueing {

double balking_reward(RewardKind kind, const RewardParams& p, const Observation& o, bool joined,
                      bool failed) {
  const double n_q = o.queue_length;
  if (kind == RewardKind::kThesis62) {
    if (joined) return 1.0 / (n_q + 1.0);
    return failed ? p.r_f : p.r_t;
  }
  if (joined) {
    const double cost = p.r_s * (n_q * p.mean_service_s + p.mean_service_s);
    return kind == RewardKind::kLiteral ? cost : -cost;
  }
  if (failed) return p.r_f * (p.mean_service_s / p.arrival_rate_per_s) + n_q;
  return p.r_t;
}

}  // namespace flotilla::queueing

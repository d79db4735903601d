// The rewards of the balking learners (docs/balking.md): the single learner's of thesis 6.2.2
// (join 1/(N_q + 1), the printed 1/N_q read as the joiner's position), the 6.3 rewards as a time
// cost (the canonical reading: join costs -(N_q mu_bar + t_serv)), and the 6.3 rewards as printed
// (`literal`: the join term positive, so longer queues pay more).
#pragma once

#include "engine/queueing/observation.h"

namespace flotilla::queueing {

enum class RewardKind { kThesis62, kTimeCost, kLiteral };

struct RewardParams {
  double r_s = 1.0;                    // R_S
  double r_f = -2.0;                   // R_F
  double r_t = 0.3;                    // R_T
  double mean_service_s = 1.0 / 0.27;  // mu_bar (and t_serv: one service rate for all types)
  double arrival_rate_per_s = 0.25;    // lambda_bar
};

// The reward of one decision: `joined`, or balked and `failed` or not.
double balking_reward(RewardKind kind, const RewardParams& p, const Observation& o, bool joined,
                      bool failed);

}  // namespace flotilla::queueing

// The myopic Leave rule (leave_rule.h).
#include "engine/queueing/learners/leave_rule.h"

namespace flotilla::queueing {

bool LeaveRuleAgent::leave(const Observation& o, double waited_s) {
  (void)waited_s;  // memoryless service: the time already waited does not change what is left
  const double stay = -(o.queue_length + 1) * params_.mean_service_s;
  const double go =
      o.p_fail * balking_reward(RewardKind::kTimeCost, params_, o, false, true) +
      (1.0 - o.p_fail) * balking_reward(RewardKind::kTimeCost, params_, o, false, false);
  return stay < go;
}

}  // namespace flotilla::queueing

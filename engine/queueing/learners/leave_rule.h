// The Leave action of thesis 7.2 with a rule, not a learner: any agent decides the joins, and a
// waiting boat leaves the queue when the rest of its expected sojourn, (ahead + 1) mean service
// times, costs more than a balk is expected to under the time-cost reward (spec 2.8):
// leave iff -(ahead + 1) mu_bar < p_fail r(balk, fails) + (1 - p_fail) r(balk, succeeds), with
// N_q = the number ahead. With the defaults an E3 request leaves with one ahead, E2 with three,
// E1 with seven.
#pragma once

#include "engine/queueing/learners/balking_rewards.h"
#include "engine/queueing/team_model.h"

namespace flotilla::queueing {

class LeaveRuleAgent final : public TeamAgent {
 public:
  LeaveRuleAgent(TeamAgent& joins, const RewardParams& params) : joins_(joins), params_(params) {}

  bool join(const Observation& o) override { return joins_.join(o); }
  bool outcome(const Observation& o, bool joined, bool failed) override {
    return joins_.outcome(o, joined, failed);
  }
  void episode_end() override { joins_.episode_end(); }

  bool offers_leave() const override { return true; }
  bool leave(const Observation& o, double waited_s) override;

 private:
  TeamAgent& joins_;
  RewardParams params_;
};

}  // namespace flotilla::queueing

// Balking policies: the rule by which a boat joins the operator's queue or balks. Always join
// (FIFO/SJF baselines), Naor's threshold (thesis 3.x, Naor 1969), the dynamic threshold of thesis
// eq. 6.1, state-dependent joining probabilities b_n, per-type thresholds, and the interface of a
// learned (action-value) policy.
#pragma once

#include <string>
#include <vector>

#include "engine/core/rng.h"
#include "engine/queueing/observation.h"

namespace flotilla::queueing {

class BalkingPolicy {
 public:
  virtual ~BalkingPolicy() = default;
  // true: join the queue; false: balk.
  virtual bool join(const Observation& o) = 0;
};

class AlwaysJoin final : public BalkingPolicy {
 public:
  bool join(const Observation&) override { return true; }
};

// Naor (1969): reward R for service, cost C per second in the system, service rate mu. Naor's rule
// joins iff (n + 1) C / mu <= R, i.e. n < n_s = floor(R mu / C) (the joiner's own service counted).
// `thesis_eq_3_6` uses the thesis' printed form R - n C / mu >= 0 instead (join iff n <= R mu / C).
class NaorThreshold final : public BalkingPolicy {
 public:
  NaorThreshold(double reward, double cost_per_s, double service_rate, bool thesis_eq_3_6 = false);
  bool join(const Observation& o) override;
  double nu_s() const { return nu_s_; }

 private:
  double nu_s_;
  bool thesis_form_;
};

// Eq. 6.1: join iff N_q <= R(type) mu / C(k), R(type) = alpha p_fail(type), C(k) = beta / k
// (`kBetaOverK`, as printed) or beta k (`kBetaTimesK`, the reading of the prose at l. 896).
enum class ThresholdCost { kBetaOverK, kBetaTimesK };

class DynamicThreshold final : public BalkingPolicy {
 public:
  DynamicThreshold(double alpha, double beta, double service_rate,
                   ThresholdCost cost = ThresholdCost::kBetaOverK);
  bool join(const Observation& o) override;
  // The largest N_q at which a request of failure probability p_fail with k tasks joins (-1:
  // never joins): floor(R mu / C(k)).
  int threshold(double p_fail, int tasks_left) const;

 private:
  double alpha_, beta_, mu_;
  ThresholdCost cost_;
};

// An arrival that finds n in the system joins with probability b_n (the last value repeats);
// draws from its own stream.
class JoinProbabilities final : public BalkingPolicy {
 public:
  JoinProbabilities(std::vector<double> b, RngStream rng);
  bool join(const Observation& o) override;
  const std::vector<double>& b() const { return b_; }

 private:
  std::vector<double> b_;
  RngStream rng_;
};

// Joins iff N_q <= max_queue[type] (a negative entry never joins).
class TypeThresholds final : public BalkingPolicy {
 public:
  explicit TypeThresholds(std::vector<int> max_queue) : max_queue_(std::move(max_queue)) {}
  bool join(const Observation& o) override;

 private:
  std::vector<int> max_queue_;
};

// A policy read off action values (a learned Q-table): join iff Q(join) >= Q(balk), so ties and
// unvisited states join.
class ActionValuePolicy : public BalkingPolicy {
 public:
  virtual double join_value(const Observation& o) const = 0;
  virtual double balk_value(const Observation& o) const = 0;
  bool join(const Observation& o) final { return join_value(o) >= balk_value(o); }
};

}  // namespace flotilla::queueing

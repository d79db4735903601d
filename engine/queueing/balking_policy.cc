// The balking rules (see balking_policy.h).
#include "engine/queueing/balking_policy.h"

#include <cmath>
#include <utility>

namespace flotilla::queueing {

NaorThreshold::NaorThreshold(double reward, double cost_per_s, double service_rate,
                             bool thesis_eq_3_6)
    : nu_s_(reward * service_rate / cost_per_s), thesis_form_(thesis_eq_3_6) {}

bool NaorThreshold::join(const Observation& o) {
  const double n = o.queue_length;
  return thesis_form_ ? n <= nu_s_ : n + 1.0 <= nu_s_;
}

DynamicThreshold::DynamicThreshold(double alpha, double beta, double service_rate,
                                   ThresholdCost cost)
    : alpha_(alpha), beta_(beta), mu_(service_rate), cost_(cost) {}

int DynamicThreshold::threshold(double p_fail, int tasks_left) const {
  const double k = tasks_left;
  const double cost = cost_ == ThresholdCost::kBetaOverK ? beta_ / k : beta_ * k;
  const double x = alpha_ * p_fail * mu_ / cost;
  return x < 0.0 ? -1 : static_cast<int>(std::floor(x));
}

bool DynamicThreshold::join(const Observation& o) {
  return o.queue_length <= threshold(o.p_fail, o.tasks_left);
}

JoinProbabilities::JoinProbabilities(std::vector<double> b, RngStream rng)
    : b_(std::move(b)), rng_(rng) {}

bool JoinProbabilities::join(const Observation& o) {
  const std::size_t n = static_cast<std::size_t>(o.queue_length);
  const double p = b_.empty() ? 1.0 : b_[n < b_.size() ? n : b_.size() - 1];
  return rng_.uniform01() < p;
}

bool TypeThresholds::join(const Observation& o) {
  const std::size_t t = static_cast<std::size_t>(o.type);
  return t < max_queue_.size() && o.queue_length <= max_queue_[t];
}

}  // namespace flotilla::queueing

// Event loop of the plain queue: arrivals in order, departures processed up to each arrival.
#include "engine/queueing/open_queue.h"

#include <algorithm>
#include <cmath>

#include "engine/core/rng.h"
#include "engine/queueing/random_draws.h"

namespace flotilla::queueing {
namespace {

constexpr double kZ999 = 3.2905;  // two-sided 99.9 % normal quantile

// Accumulates per-customer values into equal batches (by customer index) for batch means.
class BatchMeans {
 public:
  BatchMeans(std::uint64_t expected, int batches)
      : per_batch_(std::max<std::uint64_t>(1, expected / static_cast<std::uint64_t>(batches))) {}
  void add(double x) {
    sum_ += x;
    batch_sum_ += x;
    ++n_;
    if (++in_batch_ == per_batch_) {
      batch_means_.push_back(batch_sum_ / static_cast<double>(per_batch_));
      batch_sum_ = 0.0;
      in_batch_ = 0;
    }
  }
  Estimate estimate() const {
    Estimate e;
    e.mean = n_ ? sum_ / static_cast<double>(n_) : 0.0;
    const std::size_t k = batch_means_.size();
    if (k >= 2) {
      double m = 0.0;
      for (double b : batch_means_) m += b;
      m /= static_cast<double>(k);
      double ss = 0.0;
      for (double b : batch_means_) ss += (b - m) * (b - m);
      e.half_width = kZ999 * std::sqrt(ss / static_cast<double>(k - 1) / static_cast<double>(k));
    }
    return e;
  }

 private:
  std::uint64_t per_batch_;
  std::uint64_t in_batch_ = 0, n_ = 0;
  double sum_ = 0.0, batch_sum_ = 0.0;
  std::vector<double> batch_means_;
};

}  // namespace

OpenQueueResult simulate_open_queue(const OpenQueueConfig& c, BalkingPolicy* policy,
                                    std::uint64_t seed) {
  RngStream arrivals(seed, "queue/arrivals"), service(seed, "queue/service"),
      types(seed, "queue/types"), failure(seed, "queue/failure");
  std::vector<double> cumulative;
  double share_sum = 0.0;
  for (const RequestType& t : c.types) cumulative.push_back(share_sum += t.share);
  AlwaysJoin always;
  BalkingPolicy& decide = policy != nullptr ? *policy : always;
  HelpQueue queue(c.discipline);
  OpenQueueResult r;
  // Expected joined customers is unknown with balking; batch by arrivals counted, which keeps the
  // batches comparable (the estimate's mean is still per joined customer).
  BatchMeans wait(c.arrivals, c.batches), sojourn(c.arrivals, c.batches);
  bool in_service = false;
  Request current;
  bool current_counted = false;
  double busy_until = 0.0, now = 0.0;
  double area_system = 0.0, area_queue = 0.0, time_empty = 0.0;
  double measure_start = 0.0;
  bool measuring = c.warmup_arrivals == 0;
  const std::uint64_t first_counted = c.warmup_arrivals;

  auto in_system = [&] { return static_cast<double>(queue.size()) + (in_service ? 1.0 : 0.0); };
  auto integrate_to = [&](double t) {
    if (measuring) {
      const double dt = t - now;
      const double n = in_system();
      area_system += n * dt;
      area_queue += static_cast<double>(queue.size()) * dt;
      if (n == 0.0) time_empty += dt;
    }
    now = t;
  };
  auto start = [&](const Request& req, double t) {
    current = req;
    current_counted = req.sequence >= first_counted;
    in_service = true;
    busy_until = t + req.service_s;
    if (current_counted) {
      wait.add(t - req.arrival_s);
      sojourn.add(busy_until - req.arrival_s);
    }
  };
  auto depart = [&] {
    integrate_to(busy_until);
    if (current_counted) ++r.served;
    in_service = false;
    if (!queue.empty()) start(queue.pop_next(), now);
  };

  const std::uint64_t total = c.warmup_arrivals + c.arrivals;
  double t_arrival = 0.0;
  for (std::uint64_t i = 0; i < total; ++i) {
    t_arrival += exponential(arrivals, c.arrival_rate_per_s);
    while (in_service && busy_until <= t_arrival) depart();
    integrate_to(t_arrival);
    if (i == first_counted && !measuring) {
      measuring = true;
      measure_start = now;
    }
    const bool counted = i >= first_counted;
    const double service_s = exponential(service, c.service_rate_per_s);
    Observation o;
    o.queue_length = static_cast<int>(in_system());
    o.tasks_left = 1;
    o.time_s = now;
    if (!c.types.empty()) {
      const double u = types.uniform01() * share_sum;
      std::size_t t = 0;
      while (t + 1 < cumulative.size() && u >= cumulative[t]) ++t;
      o.type = static_cast<int>(t);
      o.p_fail = c.types[t].p_fail;
    }
    const double u_fail = failure.uniform01();
    if (counted) ++r.arrivals;
    if (c.capacity > 0 && o.queue_length >= c.capacity) {
      if (counted) ++r.blocked;
      continue;
    }
    if (!decide.join(o)) {
      if (counted) {
        ++r.balked;
        if (u_fail < o.p_fail) ++r.failed;
      }
      continue;
    }
    if (counted) ++r.joined;
    const Request req{now, service_s, i, -1, o.type};
    if (!in_service) {
      start(req, now);
    } else {
      queue.push(req);
    }
  }
  r.elapsed_s = now - measure_start;
  r.wait_s = wait.estimate();
  r.sojourn_s = sojourn.estimate();
  if (r.elapsed_s > 0.0) {
    r.mean_in_system = area_system / r.elapsed_s;
    r.mean_in_queue = area_queue / r.elapsed_s;
    r.p_empty = time_empty / r.elapsed_s;
    r.effective_arrival_rate_per_s = static_cast<double>(r.joined) / r.elapsed_s;
  }
  return r;
}

}  // namespace flotilla::queueing

// The plain single-server queue (`flotilla queue simulate`): Poisson arrivals, exponential service,
// an optional capacity K (in the system), FIFO or SJF, and any balking policy seeing the number in
// the system. Steady-state estimates after a warm-up, with batch-means confidence half-widths, so
// anyone can check it against textbook results (closed_forms.h).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/queueing/balking_policy.h"
#include "engine/queueing/help_queue.h"
#include "engine/queueing/request_types.h"

namespace flotilla::queueing {

struct OpenQueueConfig {
  double arrival_rate_per_s = 0.135;
  double service_rate_per_s = 0.27;
  int capacity = 0;  // K in the system; 0: unbounded
  Discipline discipline = Discipline::kFifo;
  std::uint64_t arrivals = 1'000'000;  // counted after the warm-up
  std::uint64_t warmup_arrivals = 10'000;
  int batches = 50;                // for the batch-means half-widths
  std::vector<RequestType> types;  // empty: untyped; else drawn per arrival, failures counted
};

// A mean with the 99.9 % batch-means confidence half-width (normal quantile 3.29).
struct Estimate {
  double mean = 0.0;
  double half_width = 0.0;
};

struct OpenQueueResult {
  std::uint64_t arrivals = 0, joined = 0, blocked = 0, balked = 0, failed = 0, served = 0;
  Estimate wait_s;              // in the queue, per joined arrival (Wq)
  Estimate sojourn_s;           // in the system, per joined arrival (W)
  double mean_in_system = 0.0;  // time average L
  double mean_in_queue = 0.0;   // time average Lq
  double p_empty = 0.0;         // fraction of time empty (P0)
  double blocked_fraction() const { return arrivals ? double(blocked) / double(arrivals) : 0.0; }
  double balked_fraction() const { return arrivals ? double(balked) / double(arrivals) : 0.0; }
  // Blocked or balked: every arrival that did not join.
  double lost_fraction() const {
    return arrivals ? double(arrivals - joined) / double(arrivals) : 0.0;
  }
  double failed_fraction() const { return arrivals ? double(failed) / double(arrivals) : 0.0; }
  double effective_arrival_rate_per_s = 0.0;  // joined per second
  double elapsed_s = 0.0;
};

// Runs the queue with `policy` deciding every arrival (nullptr: always join). Streams
// queue/arrivals, queue/service, queue/types, queue/failure under `seed`.
OpenQueueResult simulate_open_queue(const OpenQueueConfig& config, BalkingPolicy* policy,
                                    std::uint64_t seed);

}  // namespace flotilla::queueing

// The built-in oracles of `flotilla queue check` (spec section 5): each simulates one textbook case
// with the plain queue or the team model and compares it with its closed form. The same list is
// asserted by tests/queueing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace flotilla::queueing {

struct OracleResult {
  std::string name;  // "mm1.wq"
  std::string what;  // "M/M/1 mean wait in queue, rho = 0.5"
  double simulated = 0.0;
  double exact = 0.0;
  double half_width = 0.0;  // 99.9 % confidence half-width of `simulated`
  bool integer = false;     // an exact integer result (a threshold), compared exactly
  double relative_error() const;
  bool passes(double tolerance = 0.01) const;
};

// `scale` multiplies every run length (1: the lengths that give half-widths below 0.3 %). The
// steady-state cases run 20 independent replications (each with its own warm-up); the half-width
// is Student's t (19 degrees of freedom) on the replication means.
std::vector<OracleResult> run_queue_oracles(std::uint64_t seed, double scale = 1.0);

}  // namespace flotilla::queueing

// Every oracle of `flotilla queue check` within 1 % of its closed form over long runs, with a
// 99.9 % confidence half-width below 0.3 % so that the 1 % check has power.
#include "engine/queueing/oracles.h"

#include <gtest/gtest.h>

namespace flotilla::queueing {
namespace {

TEST(QueueOracles, SimulationMatchesEveryClosedFormWithinOnePercent) {
  const std::vector<OracleResult> results = run_queue_oracles(20260612);
  ASSERT_GE(results.size(), 20u);
  for (const OracleResult& r : results) {
    EXPECT_TRUE(r.passes(0.01)) << r.name << ": " << r.what << ": simulated " << r.simulated
                                << " exact " << r.exact;
    if (r.integer) {
      EXPECT_EQ(r.simulated, r.exact) << r.name;  // thresholds compare exactly
    } else {
      EXPECT_GT(r.half_width, 0.0) << r.name;
      EXPECT_LT(r.half_width / r.exact, 0.003)
          << r.name << ": run too short for a 1 % check (half-width " << r.half_width << ")";
    }
  }
}

}  // namespace
}  // namespace flotilla::queueing

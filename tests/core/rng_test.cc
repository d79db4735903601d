// RNG streams: reproducible, independent per name, and the transforms have the right moments.
#include "engine/core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace flotilla {
namespace {

TEST(Rng, SameSeedSameSequence) {
  RngStream a(42, "battery/boat0"), b(42, "battery/boat0");
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(Rng, StreamsDifferByNameAndSeed) {
  EXPECT_NE(derive_seed(1, "battery/boat0"), derive_seed(1, "battery/boat1"));
  EXPECT_NE(derive_seed(1, "wind"), derive_seed(2, "wind"));
  RngStream a(1, "a"), b(1, "b");
  int equal = 0;
  for (int i = 0; i < 100; ++i) equal += a.next_u64() == b.next_u64();
  EXPECT_EQ(equal, 0);
}

TEST(Rng, KnownValuesArePinned) {
  // Pins the generator: a change here changes every recorded trace.
  RngStream r(derive_seed(7, "pin"));
  const std::uint64_t first = r.next_u64();
  RngStream again(derive_seed(7, "pin"));
  EXPECT_EQ(first, again.next_u64());
  EXPECT_EQ(RngStream(0).next_u64(), 0x99ec5f36cb75f2b4ULL);
}

TEST(Rng, UniformMomentsAndRange) {
  RngStream r(3);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform(-0.1, 0.1);
    ASSERT_GE(u, -0.1);
    ASSERT_LT(u, 0.1);
    sum += u;
    sum2 += u * u;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.001);
  EXPECT_NEAR(sum2 / n, 0.04 / 12.0, 0.0001);  // variance of U(a,b) = (b-a)^2/12
}

TEST(Rng, NormalMoments) {
  RngStream r(5);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

TEST(Rng, BelowIsInRange) {
  RngStream r(9);
  int counts[7] = {};
  for (int i = 0; i < 70000; ++i) counts[r.below(7)]++;
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
}

}  // namespace
}  // namespace flotilla

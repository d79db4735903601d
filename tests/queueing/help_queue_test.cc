// The operator's queue: FIFO keeps arrival order, SJF takes the smallest service time with ties by
// arrival, and both survive growth and reuse.
#include "engine/queueing/help_queue.h"

#include <gtest/gtest.h>

namespace flotilla::queueing {
namespace {

Request req(std::uint64_t seq, double service_s) {
  return {static_cast<double>(seq), service_s, seq, 0, 0};
}

TEST(HelpQueue, FifoServesInArrivalOrderAcrossGrowth) {
  HelpQueue q(Discipline::kFifo);
  std::uint64_t next_out = 0;
  for (std::uint64_t i = 0; i < 100; ++i) {
    q.push(req(i, 100.0 - static_cast<double>(i)));
    if (i % 3 == 2) {
      EXPECT_EQ(q.pop_next().sequence, next_out++);
    }
  }
  while (!q.empty()) {
    EXPECT_EQ(q.pop_next().sequence, next_out++);
  }
  EXPECT_EQ(next_out, 100u);
}

TEST(HelpQueue, SjfTakesTheShortestAndBreaksTiesByArrival) {
  HelpQueue q(Discipline::kSjf);
  q.push(req(0, 5.0));
  q.push(req(1, 2.0));
  q.push(req(2, 2.0));
  q.push(req(3, 9.0));
  q.push(req(4, 0.5));
  EXPECT_EQ(q.pop_next().sequence, 4u);
  EXPECT_EQ(q.pop_next().sequence, 1u);
  EXPECT_EQ(q.pop_next().sequence, 2u);
  q.push(req(5, 1.0));
  EXPECT_EQ(q.pop_next().sequence, 5u);
  EXPECT_EQ(q.pop_next().sequence, 0u);
  EXPECT_EQ(q.pop_next().sequence, 3u);
  EXPECT_TRUE(q.empty());
}

TEST(HelpQueue, ClearEmptiesForReuse) {
  HelpQueue q(Discipline::kFifo);
  for (std::uint64_t i = 0; i < 10; ++i) q.push(req(i, 1.0));
  q.clear();
  EXPECT_EQ(q.size(), 0u);
  q.push(req(42, 1.0));
  EXPECT_EQ(q.pop_next().sequence, 42u);
}

}  // namespace
}  // namespace flotilla::queueing

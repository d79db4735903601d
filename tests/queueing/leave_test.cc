// The Leave action (thesis 7.2): withdrawing a waiting request from the FIFO ring and the SJF
// heap keeps the order of the rest; in the team model an agent that never leaves changes nothing
// (the other streams are untouched), and one that always leaves empties the queue at each event
// with its wait counted and failures drawn.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/queueing/help_queue.h"
#include "engine/queueing/team_model.h"

namespace flotilla::queueing {
namespace {

std::vector<std::uint64_t> drain(HelpQueue& q) {
  std::vector<std::uint64_t> order;
  while (!q.empty()) order.push_back(q.pop_next().sequence);
  return order;
}

TEST(Leave, RemovingKeepsTheOrderOfTheRest) {
  const double sizes[] = {5.0, 1.0, 4.0, 2.0, 3.0, 0.5, 6.0};
  for (Discipline d : {Discipline::kFifo, Discipline::kSjf}) {
    HelpQueue q(d);
    // Wrap the FIFO ring: push and pop a few first.
    for (std::uint64_t s = 100; s < 110; ++s) q.push({0.0, 1.0, s, 0, 0});
    for (int i = 0; i < 10; ++i) q.pop_next();
    for (std::uint64_t s = 0; s < 7; ++s) q.push({0.0, sizes[s], s, static_cast<int>(s), 0});
    // Sequence 3 (size 2): ahead of it FIFO 0, 1, 2; SJF sizes 1, 0.5.
    Request r3{0.0, 2.0, 3, 3, 0};
    EXPECT_EQ(q.ahead_of(r3), d == Discipline::kFifo ? 3U : 2U);
    EXPECT_TRUE(q.remove(3));
    EXPECT_FALSE(q.remove(3));
    EXPECT_TRUE(q.remove(5));
    EXPECT_EQ(q.size(), 5U);
    const std::vector<std::uint64_t> want = d == Discipline::kFifo
                                                ? std::vector<std::uint64_t>{0, 1, 2, 4, 6}
                                                : std::vector<std::uint64_t>{1, 4, 2, 0, 6};
    EXPECT_EQ(drain(q), want);
  }
}

class Joiner : public TeamAgent {
 public:
  bool join(const Observation&) override { return true; }
};

class NeverLeaves final : public Joiner {
 public:
  bool offers_leave() const override { return true; }
  bool leave(const Observation&, double) override {
    ++asked;
    return false;
  }
  int asked = 0;
};

class AlwaysLeaves final : public Joiner {
 public:
  bool offers_leave() const override { return true; }
  bool leave(const Observation& o, double waited_s) override {
    EXPECT_GE(o.queue_length, 1);  // the one in service at least is ahead
    EXPECT_GE(waited_s, 0.0);
    return true;
  }
  void left(const Observation&, bool failed) override { failures += failed ? 1 : 0; }
  int failures = 0;
};

TEST(Leave, NeverLeavingChangesNothingAndAlwaysLeavingWithdrawsTheWaiting) {
  TeamConfig c;
  c.events_per_episode = 30;
  for (Discipline d : {Discipline::kFifo, Discipline::kSjf}) {
    c.discipline = d;
    TeamSim plain(c, 9), asked(c, 9), leaving(c, 9);
    Joiner j;
    NeverLeaves n;
    AlwaysLeaves a;
    int leaves = 0, failures = 0;
    double plain_wait = 0.0, leaving_wait = 0.0;
    for (int e = 0; e < 50; ++e) {
      const EpisodeStats p = plain.run_episode(j);
      const EpisodeStats q = asked.run_episode(n);
      EXPECT_EQ(p.total_wait_s, q.total_wait_s);
      EXPECT_EQ(p.served, q.served);
      EXPECT_EQ(q.leaves, 0);
      const EpisodeStats l = leaving.run_episode(a);
      EXPECT_EQ(l.joins, 30);
      EXPECT_EQ(l.served + l.leaves, 30);
      plain_wait += p.total_wait_s;
      leaving_wait += l.total_wait_s;
      leaves += l.leaves;
      failures += l.failures;
    }
    EXPECT_LT(leaving_wait, 0.5 * plain_wait);
    EXPECT_GT(n.asked, 100);
    EXPECT_GT(leaves, 200);
    EXPECT_EQ(failures, a.failures);
    // Failures of the leavers at the mix's mean p_fail 0.5: within 5 SD.
    EXPECT_NEAR(failures, 0.5 * leaves, 5.0 * std::sqrt(0.25 * leaves));
  }
}

}  // namespace
}  // namespace flotilla::queueing

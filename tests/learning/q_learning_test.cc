// Q-learning converges to the known Q* of a small deterministic MDP; epsilon-greedy explores at
// the rate it is given; dense and keyed tables behave alike.
#include "engine/learning/q_learning.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace flotilla::learning {
namespace {

// Two states, two actions, deterministic: s0-a0 -> s1 (r 1), s0-a1 -> s0 (r 0),
// s1-a0 -> s0 (r 0), s1-a1 -> s1 (r 2).
struct Step {
  int next;
  double reward;
};
constexpr Step kMdp[2][2] = {{{1, 1.0}, {0, 0.0}}, {{0, 0.0}, {1, 2.0}}};

std::array<std::array<double, 2>, 2> q_star(double gamma) {
  std::array<std::array<double, 2>, 2> q{};
  for (int it = 0; it < 5000; ++it) {
    auto next = q;
    for (int s = 0; s < 2; ++s) {
      for (int a = 0; a < 2; ++a) {
        const Step st = kMdp[s][a];
        next[s][a] = st.reward + gamma * std::max(q[st.next][0], q[st.next][1]);
      }
    }
    q = next;
  }
  return q;
}

TEST(QLearning, ConvergesToQStarOnADeterministicMdp) {
  const LearningRates rates{0.5, 0.9};
  const auto star = q_star(rates.gamma);
  EXPECT_NEAR(star[1][1], 20.0, 1e-9);  // 2 / (1 - 0.9)
  EXPECT_NEAR(star[0][0], 1.0 + 0.9 * 20.0, 1e-9);
  for (const std::uint64_t dense : {std::uint64_t{2}, std::uint64_t{0}}) {
    QTable q(2, dense);
    EpsilonGreedy explore(0.5, RngStream(3));
    int s = 0;
    for (int step = 0; step < 20000; ++step) {
      const int a = explore.choose(q, static_cast<std::uint64_t>(s));
      const Step st = kMdp[s][a];
      q_update(q, static_cast<std::uint64_t>(s), a, st.reward, static_cast<std::uint64_t>(st.next),
               rates);
      s = st.next;
    }
    for (int st = 0; st < 2; ++st) {
      for (int a = 0; a < 2; ++a) {
        EXPECT_NEAR(q.value(static_cast<std::uint64_t>(st), a), star[st][a], 1e-6)
            << "dense " << dense << " s" << st << " a" << a;
      }
    }
    EXPECT_EQ(q.greedy_action(0), 0);
    EXPECT_EQ(q.greedy_action(1), 1);
  }
}

TEST(QLearning, TerminalTargetIsTheRewardAlone) {
  QTable q(2, 1);
  q_update(q, 0, 1, 4.0, std::nullopt, {0.25, 0.9});
  EXPECT_DOUBLE_EQ(q.value(0, 1), 1.0);
}

TEST(EpsilonGreedy, ExploresAtItsRateAndPrefersTheGreedyAction) {
  QTable q(2, 1);
  q.row(0)[1] = 1.0;  // greedy: action 1
  EpsilonGreedy e(0.1, RngStream(5));
  int zeros = 0;
  const int n = 200'000;
  for (int i = 0; i < n; ++i) zeros += e.choose(q, 0) == 0 ? 1 : 0;
  // action 0 only when exploring and drawing it: 0.05; 99.9 % band 3.29 sqrt(.05 .95 / n)
  EXPECT_NEAR(static_cast<double>(zeros) / n, 0.05, 0.0017);
}

TEST(QTable, KeyedTablesGrowOnWriteAndTieToTheFirstAction) {
  QTable q(2, 0);
  EXPECT_EQ(q.find(123456789), nullptr);
  EXPECT_EQ(q.greedy_action(123456789), 0);
  q.row(123456789)[1] = -1.0;
  EXPECT_EQ(q.rows(), 1u);
  EXPECT_EQ(q.greedy_action(123456789), 0);
  QTable other(2, 0);
  other.row(123456789)[1] = -1.0;
  EXPECT_EQ(q.content_hash(), other.content_hash());
  other.row(5)[0] = 0.0;
  EXPECT_NE(q.content_hash(), other.content_hash());
}

}  // namespace
}  // namespace flotilla::learning

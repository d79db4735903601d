// The team model: the exponential draw, determinism, common random numbers across policies, the
// task and failure accounting, SJF against FIFO on the same events, the absorbing and autonomous
// modes, and an agent ending the episode.
#include "engine/queueing/team_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/queueing/random_draws.h"

namespace flotilla::queueing {
namespace {

EpisodeStats run(const TeamConfig& c, BalkingPolicy& p, std::uint64_t seed,
                 std::vector<ServedRequest>* served = nullptr) {
  TeamSim sim(c, seed);
  sim.record_served(served);
  std::vector<BalkingPolicy*> per(static_cast<std::size_t>(c.boats), &p);
  PolicyAgent agent(per);
  return sim.run_episode(agent);
}

TEST(Exponential, MeanAndVarianceOverAMillionDraws) {
  RngStream rng(11);
  const int n = 1'000'000;
  double s = 0.0, ss = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = exponential(rng, 0.27);
    s += x;
    ss += x * x;
  }
  const double mean = s / n, var = ss / n - mean * mean;
  EXPECT_NEAR(mean / (1.0 / 0.27), 1.0, 0.005);
  EXPECT_NEAR(var / (1.0 / (0.27 * 0.27)), 1.0, 0.005);
}

TEST(TeamModel, SameSeedSameEpisodes) {
  AlwaysJoin always;
  const EpisodeStats a = run({}, always, 5), b = run({}, always, 5), c = run({}, always, 6);
  EXPECT_EQ(a.total_wait_s, b.total_wait_s);
  EXPECT_NE(a.total_wait_s, c.total_wait_s);
}

TEST(TeamModel, AlwaysJoinServesEveryRequestInArrivalOrder) {
  AlwaysJoin always;
  std::vector<ServedRequest> served;
  const EpisodeStats e = run({}, always, 3, &served);
  EXPECT_EQ(e.requests, 30);
  EXPECT_EQ(e.joins, 30);
  EXPECT_EQ(e.balks, 0);
  ASSERT_EQ(served.size(), 30u);
  double sum = 0.0;
  for (std::size_t i = 0; i < served.size(); ++i) {
    EXPECT_EQ(served[i].request.sequence, i);
    if (i > 0) {
      EXPECT_EQ(served[i].start_s, std::max(served[i - 1].end_s, served[i].request.arrival_s));
    }
    sum += served[i].end_s - served[i].request.arrival_s;
  }
  EXPECT_NEAR(e.total_wait_s, sum, 1e-9);
}

TEST(TeamModel, ThirtyEventsGiveEveryBoatItsSixTasks) {
  // A probe policy that records the tasks each decision sees.
  struct Probe : BalkingPolicy {
    std::vector<int> seen[5];
    bool join(const Observation& o) override {
      seen[o.boat].push_back(o.tasks_left);
      return true;
    }
  } probe;
  run({}, probe, 9);
  for (const auto& s : probe.seen) {
    ASSERT_EQ(s.size(), 6u);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(s[static_cast<std::size_t>(i)], 6 - i);
  }
}

TEST(TeamModel, SjfBeatsFifoOnTheSameEvents) {
  AlwaysJoin always;
  TeamConfig sjf;
  sjf.discipline = Discipline::kSjf;
  double fifo_sum = 0.0, sjf_sum = 0.0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    const EpisodeStats f = run({}, always, seed), s = run(sjf, always, seed);
    // Same events and service times: the total work and the last completion agree.
    EXPECT_NEAR(f.end_s, s.end_s, 1e-6);
    EXPECT_LE(s.total_wait_s, f.total_wait_s + 1e-6);  // SJF minimises the sum, pathwise
    fifo_sum += f.total_wait_s;
    sjf_sum += s.total_wait_s;
  }
  EXPECT_LT(sjf_sum, 0.9 * fifo_sum);
}

TEST(TeamModel, AlwaysBalkFailsWithTheTypesProbability) {
  struct Balk : BalkingPolicy {
    bool join(const Observation&) override { return false; }
  } balk;
  TeamSim sim(TeamConfig{}, 4);
  std::vector<BalkingPolicy*> per(5, &balk);
  PolicyAgent agent(per);
  long failures = 0, requests = 0;
  for (int i = 0; i < 20'000; ++i) {
    const EpisodeStats e = sim.run_episode(agent);
    EXPECT_EQ(e.total_wait_s, 0.0);
    failures += e.failures;
    requests += e.requests;
  }
  // Expected (0.9 + 0.4 + 0.2) / 3 = 0.5; 99.9 % band +-3.29 sqrt(0.25 / 600000) = 0.0021
  EXPECT_NEAR(static_cast<double>(failures) / static_cast<double>(requests), 0.5, 0.0021);
}

TEST(TeamModel, AbsorbingFailureStopsTheBoat) {
  struct Balk : BalkingPolicy {
    std::vector<int> boats;
    bool join(const Observation& o) override {
      boats.push_back(o.boat);
      return false;
    }
  } balk;
  TeamConfig c;
  c.failure = FailureMode::kAbsorbing;
  c.types = {{"always_fails", "high", 1.0, 1.0, 0.0}};
  const EpisodeStats e = run(c, balk, 1);
  EXPECT_EQ(e.requests, 5);  // each boat fails on its first event; then no boat is left
  EXPECT_EQ(e.failures, 5);
}

TEST(TeamModel, RepairJobsQueueForTheFailedBoat) {
  struct Balk : BalkingPolicy {
    bool join(const Observation&) override { return false; }
  } balk;
  TeamConfig c;
  c.failure = FailureMode::kRepair;
  c.types = {{"always_fails", "high", 1.0, 1.0, 0.0}};
  std::vector<ServedRequest> served;
  const EpisodeStats e = run(c, balk, 2, &served);
  EXPECT_EQ(e.failures, 30);
  ASSERT_EQ(served.size(), 30u);
  for (const ServedRequest& s : served) EXPECT_EQ(s.request.type, -1);
  EXPECT_GT(e.total_wait_s, 0.0);
}

TEST(TeamModel, AutonomousArrivalsNeverQueueTwoRequestsOfOneBoat) {
  struct Probe : BalkingPolicy {
    int max_queue = 0;
    bool join(const Observation& o) override {
      max_queue = std::max(max_queue, o.queue_length);
      for (std::size_t b = 0; b < o.statuses.size(); ++b) {
        if (static_cast<int>(b) != o.boat) continue;
        EXPECT_EQ(o.statuses[b], BoatStatus::kDeciding);
      }
      return true;
    }
  } probe;
  TeamConfig c;
  c.arrivals = ArrivalProcess::kAutonomous;
  c.tasks = 5000;
  TeamSim sim(c, 8);
  std::vector<BalkingPolicy*> per(5, &probe);
  PolicyAgent agent(per);
  for (int i = 0; i < 2000; ++i) sim.run_episode(agent);
  EXPECT_EQ(probe.max_queue, 4);  // the deciding boat is the fifth
}

TEST(TeamModel, AnAgentCanEndTheEpisode) {
  struct StopAtThird : TeamAgent {
    int seen = 0;
    bool join(const Observation&) override { return true; }
    bool outcome(const Observation&, bool, bool) override { return ++seen == 3; }
  } agent;
  TeamSim sim(TeamConfig{}, 1);
  const EpisodeStats e = sim.run_episode(agent);
  EXPECT_EQ(e.requests, 3);
  EXPECT_TRUE(e.stopped_by_agent);
  EXPECT_EQ(e.served, 3);  // drained
}

TEST(TeamModel, ConfigProblemsAreNamed) {
  TeamConfig c;
  EXPECT_EQ(config_problem(c), "");
  c.types[0].share = 0.9;
  EXPECT_EQ(config_problem(c), "the type shares must sum to 1");
  c = {};
  c.service_rate_per_s = 0.0;
  EXPECT_EQ(config_problem(c), "the service rate must be > 0");
}

}  // namespace
}  // namespace flotilla::queueing

// The oracle list of `flotilla queue check`: simulated value against closed form, case by case.
#include "engine/queueing/oracles.h"

#include <cmath>
#include <limits>

#include "engine/core/rng.h"
#include "engine/queueing/balking_policy.h"
#include "engine/queueing/closed_forms.h"
#include "engine/queueing/open_queue.h"
#include "engine/queueing/team_model.h"

namespace flotilla::queueing {
namespace {

constexpr double kZ999 = 3.2905;
constexpr int kReplications = 20;
constexpr double kT19_999 = 3.8834;  // two-sided 99.9 % quantile of Student's t, 19 df

std::uint64_t scaled(double n, double scale) {
  return static_cast<std::uint64_t>(std::max(1000.0, n * scale));
}

OracleResult make(std::string name, std::string what, const Estimate& sim, double exact) {
  return {std::move(name), std::move(what), sim.mean, exact, sim.half_width};
}

OracleResult make_integer(std::string name, std::string what, double sim, double exact) {
  return {std::move(name), std::move(what), sim, exact, 0.0, true};
}

// kReplications independent runs of the plain queue, each `total / kReplications` arrivals long.
struct Replicated {
  std::vector<OpenQueueResult> runs;
  template <typename F>
  Estimate of(F statistic) const {
    double s = 0.0, ss = 0.0;
    for (const OpenQueueResult& r : runs) {
      const double x = statistic(r);
      s += x;
      ss += x * x;
    }
    const double n = static_cast<double>(runs.size());
    const double m = s / n;
    return {m, kT19_999 * std::sqrt(std::max(0.0, (ss - n * m * m) / (n - 1.0)) / n)};
  }
};

Replicated replicate_open(OpenQueueConfig c, std::uint64_t total, std::uint64_t seed,
                          const std::string& name, BalkingPolicy* policy = nullptr) {
  c.arrivals = total / kReplications;
  Replicated out;
  for (int i = 0; i < kReplications; ++i) {
    out.runs.push_back(
        simulate_open_queue(c, policy, derive_seed(seed, name + "/" + std::to_string(i))));
  }
  return out;
}

double wait_of(const OpenQueueResult& r) {
  return r.wait_s.mean;
}
double sojourn_of(const OpenQueueResult& r) {
  return r.sojourn_s.mean;
}
double l_of(const OpenQueueResult& r) {
  return r.mean_in_system;
}

// Replications of the team model's episode: mean and 99.9 % half-width of total queue wait and
// sojourn per episode.
struct EpisodeTotals {
  Estimate queue_wait, sojourn;
};

EpisodeTotals replicate_team(const TeamConfig& config, std::uint64_t seed, std::uint64_t reps) {
  TeamSim sim(config, seed);
  AlwaysJoin always;
  std::vector<BalkingPolicy*> per(static_cast<std::size_t>(config.boats), &always);
  PolicyAgent agent(per);
  double s_w = 0.0, ss_w = 0.0, s_s = 0.0, ss_s = 0.0;
  for (std::uint64_t i = 0; i < reps; ++i) {
    const EpisodeStats e = sim.run_episode(agent);
    s_w += e.queue_wait_s;
    ss_w += e.queue_wait_s * e.queue_wait_s;
    s_s += e.total_wait_s;
    ss_s += e.total_wait_s * e.total_wait_s;
  }
  const double n = static_cast<double>(reps);
  auto est = [&](double s, double ss) {
    const double m = s / n;
    const double var = std::max(0.0, (ss - n * m * m) / (n - 1.0));
    return Estimate{m, kZ999 * std::sqrt(var / n)};
  };
  return {est(s_w, ss_w), est(s_s, ss_s)};
}

}  // namespace

double OracleResult::relative_error() const {
  if (exact == 0.0) return simulated == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return std::abs(simulated - exact) / std::abs(exact);
}

bool OracleResult::passes(double tolerance) const {
  return relative_error() < tolerance;
}

std::vector<OracleResult> run_queue_oracles(std::uint64_t seed, double scale) {
  std::vector<OracleResult> out;
  const double mu = 0.27;
  {  // M/M/1 at rho = 0.5 (the thesis' rho mixes too slowly for a steady-state test)
    OpenQueueConfig c;
    c.arrival_rate_per_s = 0.135;
    c.service_rate_per_s = mu;
    const Replicated r = replicate_open(c, scaled(6e7, scale), seed, "oracle/mm1");
    const QueueMeasures m = mm1(c.arrival_rate_per_s, mu);
    out.push_back(
        make("mm1.wq", "M/M/1 mean wait in queue Wq (s), rho = 0.5", r.of(wait_of), m.wq));
    out.push_back(make("mm1.w", "M/M/1 mean sojourn W (s), rho = 0.5", r.of(sojourn_of), m.w));
    out.push_back(make("mm1.l", "M/M/1 time-average number in system L", r.of(l_of), m.l));
    out.push_back(make("mm1.p0", "M/M/1 fraction of time empty P0",
                       r.of([](const OpenQueueResult& x) { return x.p_empty; }), m.p0));
  }
  {  // M/M/1/5 at the thesis' load (a threshold "join iff N_q <= 4" is K = 5)
    OpenQueueConfig c;
    c.arrival_rate_per_s = 0.25;
    c.service_rate_per_s = mu;
    c.capacity = 5;
    const Replicated r = replicate_open(c, scaled(6.5e7, scale), seed, "oracle/mm1k");
    const QueueMeasures m = mm1k(0.25, mu, 5);
    out.push_back(make("mm1k.block", "M/M/1/5 blocking probability p_K, rho = 0.926",
                       r.of([](const OpenQueueResult& x) { return x.blocked_fraction(); }),
                       m.p_block));
    out.push_back(make("mm1k.wq", "M/M/1/5 mean wait in queue Wq (s)", r.of(wait_of), m.wq));
    out.push_back(make("mm1k.w", "M/M/1/5 mean sojourn W (s)", r.of(sojourn_of), m.w));
  }
  {  // b_n = 1/(n+1) at the thesis' load
    std::vector<double> b;
    b.reserve(61);
    for (int n = 0; n < 60; ++n) b.push_back(1.0 / (n + 1.0));
    b.push_back(0.0);
    JoinProbabilities policy(b, RngStream(seed, "oracle/bn/join"));
    OpenQueueConfig c;
    c.arrival_rate_per_s = 0.25;
    c.service_rate_per_s = mu;
    const Replicated r = replicate_open(c, scaled(3.2e7, scale), seed, "oracle/bn", &policy);
    const QueueMeasures m = balking_bn(0.25, mu, b);
    out.push_back(make("bn_inverse.balk", "balking b_n = 1/(n+1): balk fraction",
                       r.of([](const OpenQueueResult& x) { return x.balked_fraction(); }),
                       m.p_block));
    out.push_back(
        make("bn_inverse.w", "balking b_n = 1/(n+1): mean sojourn W (s)", r.of(sojourn_of), m.w));
    out.push_back(make("bn_inverse.l", "balking b_n = 1/(n+1): time-average L", r.of(l_of), m.l));
  }
  {  // Table 6.1 types, E1 always, E2 iff n <= 1, E3 iff n = 0: b = 1, 2/3, 1/3, ...
    TypeThresholds policy({1000, 1, 0});
    OpenQueueConfig c;
    c.arrival_rate_per_s = 0.25;
    c.service_rate_per_s = mu;
    c.types = table_6_1_types();
    const Replicated r = replicate_open(c, scaled(2.2e7, scale), seed, "oracle/types", &policy);
    const std::vector<double> b{1.0, 2.0 / 3.0, 1.0 / 3.0};
    const QueueMeasures m = balking_bn(0.25, mu, b);
    const std::vector<double> p = balking_bn_probabilities(0.25, mu, b);
    const double fail = p[1] * (0.2 / 3.0) + (1.0 - p[0] - p[1]) * (0.6 / 3.0);
    out.push_back(make("bn_types.balk", "Table 6.1 type thresholds: balk fraction",
                       r.of([](const OpenQueueResult& x) { return x.balked_fraction(); }),
                       m.p_block));
    out.push_back(make("bn_types.fail", "Table 6.1 type thresholds: failure fraction",
                       r.of([](const OpenQueueResult& x) { return x.failed_fraction(); }), fail));
    out.push_back(
        make("bn_types.w", "Table 6.1 type thresholds: mean sojourn W (s)", r.of(sojourn_of), m.w));
  }
  {  // SJF against Phipps at rho = 0.5
    OpenQueueConfig c;
    c.arrival_rate_per_s = 0.135;
    c.service_rate_per_s = mu;
    c.discipline = Discipline::kSjf;
    const Replicated r = replicate_open(c, scaled(2e7, scale), seed, "oracle/sjf");
    out.push_back(make("sjf.wq", "SJF mean wait in queue (Phipps), rho = 0.5", r.of(wait_of),
                       phipps_sjf_wait(0.135, mu)));
  }
  {  // Naor at lambda 0.25, mu 0.27, R = 20, C = 1
    const double lambda = 0.25, reward = 20.0, cost = 1.0;
    const int n_s = naor_selfish_threshold(reward, cost, mu);
    const int n_o = naor_social_threshold_value_iteration(lambda, mu, reward, cost);
    out.push_back(make_integer("naor.n_s",
                               "Naor selfish threshold: floor(R mu / C) vs the arrivals the rule "
                               "admits from empty",
                               n_s, 0.0));
    out.push_back(make_integer("naor.n_o", "Naor social threshold: value iteration vs floor(nu_o)",
                               n_o, std::floor(naor_nu_o(lambda, mu, reward, cost))));
    out.push_back(make_integer("naor.n_o_brute",
                               "Naor social threshold: value iteration vs argmax G(n)", n_o,
                               naor_social_threshold_brute_force(lambda, mu, reward, cost)));
    {  // n_s against Naor's rule itself: the largest queue it joins, plus one
      NaorThreshold rule(reward, cost, mu);
      Observation o;
      int admitted = 0;
      for (o.queue_length = 0; rule.join(o); ++o.queue_length) ++admitted;
      out[out.size() - 3].exact = admitted;
    }
    for (const int n : {n_o, n_s}) {
      OpenQueueConfig c;
      c.arrival_rate_per_s = lambda;
      c.service_rate_per_s = mu;
      // n_s through Naor's own rule; n_o as the M/M/1/n_o it induces.
      NaorThreshold selfish(reward, cost, mu);
      if (n != n_s) c.capacity = n;
      const Replicated r =
          replicate_open(c, scaled(3.4e7, scale), seed, "oracle/naor/" + std::to_string(n),
                         n == n_s ? &selfish : nullptr);
      const Estimate gain = r.of([&](const OpenQueueResult& x) {
        return lambda * reward * (1.0 - x.lost_fraction()) - cost * x.mean_in_system;
      });
      out.push_back(make("naor.gain_" + std::to_string(n),
                         "Naor social gain G(" + std::to_string(n) + ") per second, simulated",
                         gain, naor_social_gain(lambda, mu, reward, cost, n)));
    }
  }
  {  // the transient oracle at the thesis' own load: 30 arrivals, FIFO, drained
    TeamConfig c;
    c.events_per_episode = 30;
    const EpisodeTotals e =
        replicate_team(c, derive_seed(seed, "oracle/transient"), scaled(8e5, scale));
    const TransientTotals t = transient_fifo(0.25, mu, 30);
    out.push_back(make("transient.queue_wait", "team model, 30 events, FIFO: E[sum queue wait] (s)",
                       e.queue_wait, t.queue_wait_s));
    out.push_back(make("transient.sojourn", "team model, 30 events, FIFO: E[sum sojourn] (s)",
                       e.sojourn, t.sojourn_s));
    TeamConfig a = c;
    a.arrivals = ArrivalProcess::kAutonomous;
    a.tasks = 5000;  // every boat stays eligible: the cap-5 chain
    const EpisodeTotals ea =
        replicate_team(a, derive_seed(seed, "oracle/transient_cap"), scaled(4e5, scale));
    const TransientTotals ta = transient_fifo(0.25, mu, 30, 5);
    out.push_back(make("transient_cap5.queue_wait",
                       "team model, autonomous arrivals (cap 5): E[sum queue wait] (s)",
                       ea.queue_wait, ta.queue_wait_s));
  }
  return out;
}

}  // namespace flotilla::queueing

// Closed-form results the queue simulators are checked against (docs/balking.md, spec section 5):
// M/M/1, M/M/1/K, state-dependent balking b_n, non-preemptive SJF for exponential service
// (Phipps 1956), Naor's selfish and social thresholds (formula, brute force and value iteration),
// and the exact transient FIFO oracle of an episode of n arrivals started empty and drained.
#pragma once

#include <vector>

namespace flotilla::queueing {

struct QueueMeasures {
  double p0 = 0.0;          // probability the system is empty
  double p_block = 0.0;     // probability an arrival does not join (blocking or balking)
  double l = 0.0;           // mean number in system
  double lq = 0.0;          // mean number waiting
  double w = 0.0;           // mean sojourn of a joined customer (s)
  double wq = 0.0;          // mean wait in queue of a joined customer (s)
  double lambda_eff = 0.0;  // rate of joined customers (1/s)
};

// M/M/1 (rho < 1).
QueueMeasures mm1(double lambda, double mu);
// M/M/1/K, K >= 1 in the system (p_block = p_K by PASTA).
QueueMeasures mm1k(double lambda, double mu, int k);
// Arrivals that find n join with probability b(n) (the last entry of `b` repeats); the chain is
// truncated at n_max states (its tail must be negligible).
QueueMeasures balking_bn(double lambda, double mu, const std::vector<double>& b, int n_max = 400);
// Steady-state probabilities p_0..p_{n_max} of the same chain.
std::vector<double> balking_bn_probabilities(double lambda, double mu, const std::vector<double>& b,
                                             int n_max = 400);

// Mean wait in queue of non-preemptive SJF with exponential service (Phipps): W0 integral over
// sizes of e^-u / (1 - rho + rho e^-u (1 + u))^2, Simpson on [0, 60].
double phipps_sjf_wait(double lambda, double mu);
// The wait of a job of size x: W0 / (1 - rho(x))^2.
double phipps_sjf_wait_of_size(double lambda, double mu, double x);

// Naor: reward R per service, cost C per second in the system.
int naor_selfish_threshold(double reward, double cost, double mu);       // n_s = floor(R mu / C)
double naor_nu_o(double lambda, double mu, double reward, double cost);  // by bisection
// G(n) = lambda R (1 - p_n) - C L of M/M/1/n: the social gain per second of threshold n.
double naor_social_gain(double lambda, double mu, double reward, double cost, int n);
int naor_social_threshold_brute_force(double lambda, double mu, double reward, double cost,
                                      int n_max = 200);
// The social optimum by relative value iteration on the uniformised admission-control chain
// (reward R per admitted customer, cost C n per second): the smallest n at which rejecting is
// optimal.
int naor_social_threshold_value_iteration(double lambda, double mu, double reward, double cost,
                                          int n_max = 200);

struct TransientTotals {
  double queue_wait_s = 0.0;  // E[sum of waits in queue]
  double sojourn_s = 0.0;     // E[sum of sojourns]
};
// FIFO, start empty, n Poisson arrivals, everyone joins, drained; `cap` > 0: arrivals pause while
// cap customers are in the system (the `autonomous` team model with cap boats). Exact, by the
// arrival-epoch chain.
TransientTotals transient_fifo(double lambda, double mu, int n, int cap = 0);

}  // namespace flotilla::queueing

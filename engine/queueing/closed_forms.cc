// Textbook formulas behind `flotilla queue check` and tests/queueing.
#include "engine/queueing/closed_forms.h"

#include <algorithm>
#include <cmath>

namespace flotilla::queueing {

QueueMeasures mm1(double lambda, double mu) {
  const double rho = lambda / mu;
  QueueMeasures m;
  m.p0 = 1.0 - rho;
  m.l = rho / (1.0 - rho);
  m.lq = rho * rho / (1.0 - rho);
  m.w = 1.0 / (mu - lambda);
  m.wq = rho / (mu - lambda);
  m.lambda_eff = lambda;
  return m;
}

QueueMeasures mm1k(double lambda, double mu, int k) {
  const double rho = lambda / mu;
  std::vector<double> p(static_cast<std::size_t>(k) + 1);
  double sum = 0.0;
  for (int n = 0; n <= k; ++n) sum += p[static_cast<std::size_t>(n)] = std::pow(rho, n);
  QueueMeasures m;
  for (int n = 0; n <= k; ++n) {
    const double pn = p[static_cast<std::size_t>(n)] / sum;
    m.l += n * pn;
    if (n == 0) m.p0 = pn;
    if (n == k) m.p_block = pn;
  }
  m.lq = m.l - (1.0 - m.p0);
  m.lambda_eff = lambda * (1.0 - m.p_block);
  m.w = m.l / m.lambda_eff;
  m.wq = m.w - 1.0 / mu;
  return m;
}

std::vector<double> balking_bn_probabilities(double lambda, double mu, const std::vector<double>& b,
                                             int n_max) {
  auto b_of = [&](int n) {
    if (b.empty()) return 1.0;
    return b[std::min(static_cast<std::size_t>(n), b.size() - 1)];
  };
  std::vector<double> p(static_cast<std::size_t>(n_max) + 1);
  p[0] = 1.0;
  double sum = 1.0;
  for (int n = 1; n <= n_max; ++n) {
    p[static_cast<std::size_t>(n)] = p[static_cast<std::size_t>(n - 1)] * lambda * b_of(n - 1) / mu;
    sum += p[static_cast<std::size_t>(n)];
  }
  for (double& x : p) x /= sum;
  return p;
}

QueueMeasures balking_bn(double lambda, double mu, const std::vector<double>& b, int n_max) {
  const std::vector<double> p = balking_bn_probabilities(lambda, mu, b, n_max);
  auto b_of = [&](int n) {
    if (b.empty()) return 1.0;
    return b[std::min(static_cast<std::size_t>(n), b.size() - 1)];
  };
  QueueMeasures m;
  m.p0 = p[0];
  for (int n = 0; n <= n_max; ++n) {
    const double pn = p[static_cast<std::size_t>(n)];
    m.l += n * pn;
    m.lambda_eff += lambda * b_of(n) * pn;
  }
  m.lq = m.l - (1.0 - m.p0);
  m.p_block = 1.0 - m.lambda_eff / lambda;
  m.w = m.l / m.lambda_eff;
  m.wq = m.lq / m.lambda_eff;
  return m;
}

double phipps_sjf_wait(double lambda, double mu) {
  const double rho = lambda / mu;
  const double w0 = lambda / (mu * mu);
  auto f = [&](double u) {
    const double d = 1.0 - rho + rho * std::exp(-u) * (1.0 + u);
    return std::exp(-u) / (d * d);
  };
  const int steps = 200'000;
  const double h = 60.0 / steps;
  double s = f(0.0) + f(60.0);
  for (int i = 1; i < steps; ++i) s += (i % 2 == 1 ? 4.0 : 2.0) * f(i * h);
  return w0 * s * h / 3.0;
}

double phipps_sjf_wait_of_size(double lambda, double mu, double x) {
  const double rho = lambda / mu;
  const double rho_x = rho * (1.0 - std::exp(-mu * x) * (1.0 + mu * x));
  const double w0 = lambda / (mu * mu);
  return w0 / ((1.0 - rho_x) * (1.0 - rho_x));
}

int naor_selfish_threshold(double reward, double cost, double mu) {
  return static_cast<int>(std::floor(reward * mu / cost));
}

double naor_nu_o(double lambda, double mu, double reward, double cost) {
  const double rho = lambda / mu;
  const double nu_s = reward * mu / cost;
  auto f = [&](double v) {
    return (v * (1.0 - rho) - rho * (1.0 - std::pow(rho, v))) / ((1.0 - rho) * (1.0 - rho)) - nu_s;
  };
  double lo = 0.0, hi = nu_s;  // f(0) = -nu_s < 0, and nu_o <= nu_s
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double naor_social_gain(double lambda, double mu, double reward, double cost, int n) {
  const QueueMeasures m = mm1k(lambda, mu, n);
  return lambda * reward * (1.0 - m.p_block) - cost * m.l;
}

int naor_social_threshold_brute_force(double lambda, double mu, double reward, double cost,
                                      int n_max) {
  int best = 1;
  double best_gain = naor_social_gain(lambda, mu, reward, cost, 1);
  for (int n = 2; n <= n_max; ++n) {
    const double g = naor_social_gain(lambda, mu, reward, cost, n);
    if (g > best_gain) {
      best_gain = g;
      best = n;
    }
  }
  return best;
}

int naor_social_threshold_value_iteration(double lambda, double mu, double reward, double cost,
                                          int n_max) {
  const double rate = lambda + mu;
  const auto size = static_cast<std::size_t>(n_max) + 1;
  std::vector<double> h(size, 0.0), next(size, 0.0);
  for (int iter = 0; iter < 200'000; ++iter) {
    double change = 0.0;
    for (int n = 0; n <= n_max; ++n) {
      const auto i = static_cast<std::size_t>(n);
      const double admit = n < n_max ? reward + h[i + 1] : -1e300;
      const double arrival = std::max(admit, h[i]);
      const double departure = h[n > 0 ? i - 1 : 0];
      next[i] = (-cost * n + lambda * arrival + mu * departure) / rate;
    }
    const double ref = next[0];
    for (std::size_t i = 0; i < size; ++i) {
      next[i] -= ref;
      change = std::max(change, std::abs(next[i] - h[i]));
    }
    h.swap(next);
    if (change < 1e-12) break;
  }
  for (int n = 0; n < n_max; ++n) {
    const auto i = static_cast<std::size_t>(n);
    if (reward + h[i + 1] < h[i]) return n;
  }
  return n_max;
}

TransientTotals transient_fifo(double lambda, double mu, int n, int cap) {
  // dist[m]: probability that m customers are in the system just after an arrival.
  const double q = mu / (lambda + mu);  // a departure comes before the next arrival
  std::vector<double> dist(static_cast<std::size_t>(n) + 2, 0.0), seen(dist.size(), 0.0);
  TransientTotals t;
  // The first arrival finds 0.
  seen[0] = 1.0;
  for (int k = 0; k < n; ++k) {
    double mean_seen = 0.0;
    for (std::size_t m = 0; m < seen.size(); ++m) mean_seen += static_cast<double>(m) * seen[m];
    t.queue_wait_s += mean_seen / mu;  // FIFO wait: the work of those seen (memoryless)
    // After the arrival: m + 1.
    std::fill(dist.begin(), dist.end(), 0.0);
    for (std::size_t m = 0; m + 1 < seen.size(); ++m) dist[m + 1] += seen[m];
    // What the next arrival sees.
    std::fill(seen.begin(), seen.end(), 0.0);
    for (std::size_t m = 0; m < dist.size(); ++m) {
      if (dist[m] == 0.0) continue;
      std::size_t start = m;
      double mass = dist[m];
      if (cap > 0 && static_cast<int>(m) >= cap) {
        start = m - 1;  // the clock is paused until one leaves
      }
      // From `start` customers: d departures before the arrival with probability q^d (1 - q).
      double pd = 1.0;
      for (std::size_t d = 0; d < start; ++d) {
        seen[start - d] += mass * pd * (1.0 - q);
        pd *= q;
      }
      seen[0] += mass * pd;
    }
  }
  t.sojourn_s = t.queue_wait_s + n / mu;
  return t;
}

}  // namespace flotilla::queueing

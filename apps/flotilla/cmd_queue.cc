// `flotilla queue simulate` (the plain single-server queue, so anyone can check it against a
// textbook) and `flotilla queue check` (the built-in oracles of docs/balking.md: simulated against
// closed form with the relative error; exit 1 when one is off by 1 % or more).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "apps/flotilla/cli_options.h"
#include "apps/flotilla/command_registry.h"
#include "engine/core/rng.h"
#include "engine/core/run_control.h"
#include "engine/queueing/balking_policy.h"
#include "engine/queueing/bn_expression.h"
#include "engine/queueing/closed_forms.h"
#include "engine/queueing/open_queue.h"
#include "engine/queueing/oracles.h"

namespace flotilla::cli {
namespace {

using namespace flotilla::queueing;

struct SimulateOptions {
  double arrival_rate = 0.0, service_rate = 0.0;
  int capacity = 0;
  std::string discipline = "fifo";
  std::string balking = "none";
  std::uint64_t events = 1'000'000, warmup = 10'000;
  std::optional<std::uint64_t> seed;
  bool json = false;
};

struct CheckOptions {
  std::optional<std::uint64_t> seed;
  double scale = 1.0;
};

// The --balking policy: none | naor:R,C | bn:B0,B1,... (the last repeats) | bn:EXPR (in n, e.g.
// 1/(n+1)) | threshold:N (join
// iff fewer than N in the system). nullopt with *error on bad text.
struct BalkingChoice {
  std::unique_ptr<BalkingPolicy> policy;  // nullptr: always join
  std::vector<double> b;                  // the joining probabilities it implies, when known
  bool known_b = false;
};

std::vector<double> parse_numbers(const std::string& text, std::string* error) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end == nullptr || *end != '\0' || !std::isfinite(v)) {
      *error = "'" + item + "' is not a number";
      return {};
    }
    out.push_back(v);
  }
  if (out.empty()) *error = "no numbers given";
  return out;
}

std::optional<BalkingChoice> parse_balking(const std::string& text, double mu, std::uint64_t seed,
                                           std::string* error) {
  BalkingChoice c;
  if (text == "none") {
    c.known_b = true;
    return c;
  }
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const std::string args = colon == std::string::npos ? "" : text.substr(colon + 1);
  std::string e;
  const std::vector<double> v = parse_numbers(args, &e);
  if (kind == "naor") {
    if (!e.empty() || v.size() != 2 || !(v[0] > 0.0) || !(v[1] > 0.0)) {
      *error = "--balking naor:R,C needs a reward R > 0 and a cost C > 0 per second";
      return std::nullopt;
    }
    c.policy = std::make_unique<NaorThreshold>(v[0], v[1], mu);
    const int n_s = naor_selfish_threshold(v[0], v[1], mu);
    c.b.assign(static_cast<std::size_t>(n_s), 1.0);
    c.b.push_back(0.0);
    c.known_b = true;
    return c;
  }
  if (kind == "bn") {
    std::vector<double> b = v;
    if (!e.empty()) {
      // Not a list of numbers: an expression in n, tabulated as far as the closed form sums.
      std::string why;
      const auto tabulated = tabulate_bn_expression(args, 400, &why);
      if (!tabulated) {
        *error = "--balking bn:" + args + ": " + why;
        return std::nullopt;
      }
      b = *tabulated;
    }
    bool ok = true;
    for (double p : b) ok = ok && p >= 0.0 && p <= 1.0;
    if (!ok) {
      *error = "--balking bn:B0,B1,... needs joining probabilities in [0, 1] (the last repeats)";
      return std::nullopt;
    }
    c.policy = std::make_unique<JoinProbabilities>(b, RngStream(seed, "queue/balking"));
    c.b = b;
    c.known_b = true;
    return c;
  }
  if (kind == "threshold") {
    if (!e.empty() || v.size() != 1 || v[0] < 1.0 || v[0] != std::floor(v[0])) {
      *error = "--balking threshold:N needs a whole N >= 1 (join iff fewer than N in the system)";
      return std::nullopt;
    }
    c.b.assign(static_cast<std::size_t>(v[0]), 1.0);
    c.b.push_back(0.0);
    c.policy = std::make_unique<JoinProbabilities>(c.b, RngStream(seed, "queue/balking"));
    c.known_b = true;
    return c;
  }
  *error = "unknown --balking '" + text + "' (none, naor:R,C, bn:B0,B1,..., bn:EXPR, threshold:N)";
  return std::nullopt;
}

nlohmann::json estimate_json(const Estimate& e) {
  return {{"mean", e.mean}, {"half_width_999", e.half_width}};
}

int simulate(const SimulateOptions& o) {
  if (!(o.arrival_rate > 0.0) || !(o.service_rate > 0.0)) {
    report_error("queue simulate: --arrival-rate and --service-rate must be > 0");
    return exit_status::kBadInput;
  }
  if (o.discipline != "fifo" && o.discipline != "sjf") {
    report_error("queue simulate: unknown --discipline '" + o.discipline + "' (fifo or sjf)");
    return exit_status::kBadInput;
  }
  const std::uint64_t seed = o.seed.value_or(1);
  std::string error;
  std::optional<BalkingChoice> balking = parse_balking(o.balking, o.service_rate, seed, &error);
  if (!balking) {
    report_error("queue simulate: " + error);
    return exit_status::kBadInput;
  }
  const bool sjf = o.discipline == "sjf";
  const double rho = o.arrival_rate / o.service_rate;
  const bool unbounded_plain = o.capacity == 0 && o.balking == "none";
  if (unbounded_plain && rho >= 1.0) {
    report_error(
        "queue simulate: rho = lambda / mu >= 1 without a capacity or balking: the queue "
        "grows without bound (give --capacity K or --balking)");
    return exit_status::kBadInput;
  }
  OpenQueueConfig c;
  c.arrival_rate_per_s = o.arrival_rate;
  c.service_rate_per_s = o.service_rate;
  c.capacity = o.capacity;
  c.discipline = sjf ? Discipline::kSjf : Discipline::kFifo;
  c.arrivals = o.events;
  c.warmup_arrivals = o.warmup;
  const OpenQueueResult r = simulate_open_queue(c, balking->policy.get(), seed);

  // The closed form this configuration has, if any.
  nlohmann::json exact = nullptr;
  std::optional<QueueMeasures> m;
  std::string model;
  if (!sjf) {
    std::vector<double> b = balking->b;
    if (o.capacity > 0) {  // capacity K: b_n = 0 from n = K
      b.resize(static_cast<std::size_t>(o.capacity), b.empty() ? 1.0 : b.back());
      if (balking->b.size() > static_cast<std::size_t>(o.capacity)) {
        std::copy(balking->b.begin(), balking->b.begin() + o.capacity, b.begin());
      }
      b.push_back(0.0);
    }
    if (b.empty()) {
      m = mm1(o.arrival_rate, o.service_rate);
      model = "M/M/1";
    } else if (b.back() > 0.0 && rho * b.back() >= 1.0) {
      m.reset();  // unstable tail: no steady state
    } else {
      m = balking_bn(o.arrival_rate, o.service_rate, b);
      model = o.capacity > 0 && o.balking == "none" ? "M/M/1/K" : "M/M/1 with balking b_n";
    }
  } else if (unbounded_plain) {
    const QueueMeasures f = mm1(o.arrival_rate, o.service_rate);
    exact = {{"model", "M/G/1 SJF (Phipps), exponential service"},
             {"wait_s", phipps_sjf_wait(o.arrival_rate, o.service_rate)},
             {"sojourn_s", phipps_sjf_wait(o.arrival_rate, o.service_rate) + 1.0 / o.service_rate},
             {"mean_in_system", f.l}};
  }
  if (m) {
    exact = {{"model", model},
             {"wait_s", m->wq},
             {"sojourn_s", m->w},
             {"mean_in_system", m->l},
             {"mean_in_queue", m->lq},
             {"p_empty", m->p0},
             {"lost_fraction", m->p_block},
             {"effective_arrival_rate_per_s", m->lambda_eff}};
  }
  const nlohmann::json j{{"arrival_rate_per_s", o.arrival_rate},
                         {"service_rate_per_s", o.service_rate},
                         {"capacity", o.capacity},
                         {"discipline", o.discipline},
                         {"balking", o.balking},
                         {"seed", seed},
                         {"arrivals", r.arrivals},
                         {"warmup_arrivals", o.warmup},
                         {"joined", r.joined},
                         {"blocked", r.blocked},
                         {"balked", r.balked},
                         {"lost_fraction", r.lost_fraction()},
                         {"wait_s", estimate_json(r.wait_s)},
                         {"sojourn_s", estimate_json(r.sojourn_s)},
                         {"mean_in_system", r.mean_in_system},
                         {"mean_in_queue", r.mean_in_queue},
                         {"p_empty", r.p_empty},
                         {"effective_arrival_rate_per_s", r.effective_arrival_rate_per_s},
                         {"simulated_s", r.elapsed_s},
                         {"closed_form", exact}};
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return exit_status::kOk;
  }
  std::printf("%-28s %14s %14s\n", "", "simulated", "closed form");
  auto row = [&](const char* name, double sim, const char* key) {
    if (exact.is_object() && exact.contains(key)) {
      std::printf("%-28s %14.6g %14.6g\n", name, sim, exact[key].get<double>());
    } else {
      std::printf("%-28s %14.6g %14s\n", name, sim, "-");
    }
  };
  row("wait in queue Wq (s)", r.wait_s.mean, "wait_s");
  row("sojourn W (s)", r.sojourn_s.mean, "sojourn_s");
  row("number in system L", r.mean_in_system, "mean_in_system");
  row("number waiting Lq", r.mean_in_queue, "mean_in_queue");
  row("time empty P0", r.p_empty, "p_empty");
  row("lost (blocked + balked)", r.lost_fraction(), "lost_fraction");
  if (exact.is_object()) {
    std::printf("closed form: %s\n", exact["model"].get<std::string>().c_str());
  }
  return exit_status::kOk;
}

int check(const CheckOptions& o) {
  if (!(o.scale > 0.0)) {
    report_error("queue check: --scale must be > 0");
    return exit_status::kBadInput;
  }
  const std::vector<OracleResult> results = run_queue_oracles(o.seed.value_or(20260612), o.scale);
  int failed = 0;
  std::printf("%-26s %14s %12s %14s %9s  %s\n", "oracle", "simulated", "+-99.9%", "closed form",
              "rel.err", "");
  for (const OracleResult& r : results) {
    const bool ok = r.passes(0.01);
    failed += ok ? 0 : 1;
    std::printf("%-26s %14.6g %12.3g %14.6g %8.4f%%  %s  %s\n", r.name.c_str(), r.simulated,
                r.half_width, r.exact, 100.0 * r.relative_error(), ok ? "ok  " : "FAIL",
                r.what.c_str());
  }
  std::printf("%zu oracles, %d off by 1 %% or more\n", results.size(), failed);
  return failed > 0 ? 1 : exit_status::kOk;
}

const CommandRegistration kRegistration(60, [](CLI::App& app) {
  CLI::App* queue = app.add_subcommand(
      "queue",
      "The plain help queue of the balking model and its textbook checks (docs/balking.md)");
  queue->require_subcommand(1);
  auto so = std::make_shared<SimulateOptions>();
  CLI::App* sim = queue->add_subcommand(
      "simulate", "Simulate a single-server queue (M/M/1, M/M/1/K, balking, SJF) in steady state");
  sim->add_option("--arrival-rate", so->arrival_rate, "Poisson arrival rate lambda (1/s)")
      ->required();
  sim->add_option("--service-rate", so->service_rate, "Exponential service rate mu (1/s)")
      ->required();
  sim->add_option("--capacity", so->capacity, "K in the system (0: unbounded)")
      ->check(CLI::Range(0, 1000000));
  sim->add_option("--discipline", so->discipline, "fifo or sjf (shortest drawn service first)");
  sim->add_option("--balking", so->balking,
                  "none | naor:R,C | bn:B0,B1,... (joining probability by number found; the last "
                  "repeats) | bn:EXPR (in n: + - * / ^ ( ) exp min max, e.g. 1/(n+1)) | "
                  "threshold:N");
  sim->add_option("--events", so->events, "Arrivals counted after the warm-up")
      ->check(CLI::Range(std::uint64_t{1000}, std::uint64_t{10'000'000'000}));
  sim->add_option("--warmup", so->warmup, "Arrivals before counting starts")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1'000'000'000}));
  add_seed_option(*sim, so->seed, "Master seed of the streams (default 1)");
  sim->add_flag("--json", so->json, "Print JSON (with the closed form, when there is one)");
  sim->callback([so] { set_exit_code(simulate(*so)); });

  auto co = std::make_shared<CheckOptions>();
  CLI::App* chk = queue->add_subcommand(
      "check", "Run the built-in oracles: simulation against closed forms (fails beyond 1 %)");
  add_seed_option(*chk, co->seed, "Master seed (default 20260612)");
  chk->add_option("--scale", co->scale, "Multiply every run length (default 1)");
  chk->callback([co] { set_exit_code(check(*co)); });
});

}  // namespace
}  // namespace flotilla::cli

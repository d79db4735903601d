// The figure experiments: training (cached per method), curves, and the test runs behind the bars.
#include "engine/queueing/learners/balking_figures.h"

#include <algorithm>
#include <stdexcept>

#include "engine/core/parallel_jobs.h"
#include "engine/core/rng.h"
#include "engine/learning/q_table_file.h"
#include "engine/queueing/learners/leave_rule.h"
#include "engine/queueing/request_types.h"
#include "engine/stats/descriptive.h"

namespace flotilla::queueing {
namespace {

constexpr const char* kMixes[] = {"H100", "H80-ML20", "H50-ML50", "H10-ML90", "ML100"};

std::string label_of(LearnMethod m) {
  switch (m) {
    case LearnMethod::kSingle:
      return "single learner";
    case LearnMethod::kFullState:
      return "FullState";
    case LearnMethod::kUq:
      return "LocalState-UQ";
    case LearnMethod::kOq:
      return "LocalState-OQ";
  }
  return "?";
}

// The seed of training seed k (as `flotilla learn balking` derives it, so its files match).
std::uint64_t training_seed(std::uint64_t master, int k) {
  return derive_seed(master, "learn/seed" + std::to_string(k));
}

// The environment's seed of test run r: the same for every bar (common random numbers).
std::uint64_t test_seed(std::uint64_t master, int r) {
  return derive_seed(master, "figure/test" + std::to_string(r));
}

}  // namespace

std::vector<CurveBlock> block_curve(const CurveSeries& s, int block) {
  if (block < 1) throw std::invalid_argument("block must be >= 1");
  std::vector<CurveBlock> out;
  if (s.reward.empty()) return out;
  const int episodes = static_cast<int>(s.reward.front().size());
  for (int first = 0; first < episodes; first += block) {
    const int last = std::min(episodes, first + block);
    std::vector<double> per_seed;
    for (const auto& seed : s.reward) {
      double sum = 0.0;
      for (int e = first; e < last; ++e) sum += seed[static_cast<std::size_t>(e)];
      per_seed.push_back(sum / (last - first));
    }
    const stats::SampleSummary sum = stats::summarize(per_seed);
    out.push_back({first, last - first, sum.mean, sum.sem});
  }
  return out;
}

double window_mean(const CurveSeries& s, int first, int last) {
  double sum = 0.0;
  long n = 0;
  for (const auto& seed : s.reward) {
    const int end = std::min(last, static_cast<int>(seed.size()));
    for (int e = std::max(0, first); e < end; ++e, ++n) sum += seed[static_cast<std::size_t>(e)];
  }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

std::vector<std::string> figure_ids() {
  std::vector<std::string> ids;
  for (int i = 1; i <= 16; ++i) ids.push_back("6." + std::to_string(i));
  ids.emplace_back("7.2a");
  ids.emplace_back("7.2b");
  return ids;
}

bool is_curve_figure(const std::string& id) {
  return id == "6.1" || id == "6.2" || id == "6.3" || id == "6.4" || id == "6.5";
}

FigureLab::FigureLab(BalkingSettings settings, FigureOptions options)
    : settings_(std::move(settings)), options_(std::move(options)) {
  if (options_.training_seeds < 1 || options_.test_runs < 2) {
    throw std::invalid_argument("figures need >= 1 training seed and >= 2 test runs");
  }
}

int FigureLab::episodes(LearnMethod m) const {
  if (options_.episodes > 0) return options_.episodes;
  if (settings_.episodes > 0) return settings_.episodes;
  return m == LearnMethod::kSingle ? 10000 : 5000;
}

TeamConfig FigureLab::training_team(LearnMethod m) const {
  TeamConfig t = settings_.team;
  if (t.events_per_episode == 0) t.events_per_episode = m == LearnMethod::kSingle ? 30 : 20;
  return t;
}

CurveSeries FigureLab::train_series(const std::string& label, LearnMethod m,
                                    const TrainingSchedule& schedule) {
  const LearnerConfig lc = learner_config(settings_, m);
  const TeamConfig team = training_team(m);
  CurveSeries s{
      label, std::vector<std::vector<double>>(static_cast<std::size_t>(options_.training_seeds))};
  run_parallel(s.reward.size(), options_.jobs, [&](std::size_t k) {
    const TrainingResult r =
        train_learner(lc, team, schedule, training_seed(options_.master_seed, static_cast<int>(k)));
    for (const CurvePoint& p : r.curve) s.reward[k].push_back(p.reward);
    return true;
  });
  return s;
}

const FigureLab::Trained& FigureLab::trained(LearnMethod m) {
  const auto it = trained_.find(m);
  if (it != trained_.end()) return it->second;
  Trained t{learner_config(settings_, m), training_team(m), {}};
  t.seeds.resize(static_cast<std::size_t>(options_.training_seeds));
  if (!options_.q_table_dir.empty()) {
    // The files of `flotilla learn balking`: each must carry this method's schema and config.
    const learning::ObservationSchema schema = learner_schema(t.config, t.team);
    const learning::ConfigPairs pairs = learner_config_pairs(t.config, t.team);
    const std::size_t tables = (m == LearnMethod::kUq || m == LearnMethod::kOq)
                                   ? static_cast<std::size_t>(t.team.boats)
                                   : 1;
    for (std::size_t k = 0; k < t.seeds.size(); ++k) {
      const std::string path =
          options_.q_table_dir + "/q_" + method_name(m) + "_seed" + std::to_string(k) + ".json";
      t.seeds[k].tables = learning::load_q_tables(path, schema, pairs, tables).tables;
    }
  } else {
    TrainingSchedule schedule;
    schedule.episodes = episodes(m);
    run_parallel(t.seeds.size(), options_.jobs, [&](std::size_t k) {
      t.seeds[k] = train_learner(t.config, t.team, schedule,
                                 training_seed(options_.master_seed, static_cast<int>(k)));
      return true;
    });
  }
  return trained_.emplace(m, std::move(t)).first->second;
}

CurveFigure FigureLab::curve(const std::string& id) {
  CurveFigure f;
  f.id = id;
  f.y_label = "team reward per episode";
  TrainingSchedule schedule;
  if (id == "6.1") {
    f.title = "Fig. 6.1: single learner (6.2.2), learner's reward per episode";
    f.y_label = "learner's reward per episode";
    schedule.episodes = episodes(LearnMethod::kSingle);
    f.series.push_back(
        train_series(label_of(LearnMethod::kSingle), LearnMethod::kSingle, schedule));
  } else if (id == "6.2") {
    f.title = "Fig. 6.2: FullState, LocalState-UQ, LocalState-OQ training";
    for (LearnMethod m : {LearnMethod::kFullState, LearnMethod::kUq, LearnMethod::kOq}) {
      schedule.episodes = episodes(m);
      f.series.push_back(train_series(label_of(m), m, schedule));
    }
  } else if (id == "6.3" || id == "6.4") {
    const double mu_after = id == "6.3" ? 0.37 : 0.17;
    f.title = "Fig. " + id + ": LocalState-OQ, mu 0.27 -> " + (id == "6.3" ? "0.37" : "0.17") +
              " at episode " + std::to_string(options_.switch_at);
    f.switch_at = options_.switch_at;
    schedule.episodes = episodes(LearnMethod::kOq);
    schedule.switch_at = options_.switch_at;
    schedule.service_rate_after = mu_after;
    f.series.push_back(train_series(label_of(LearnMethod::kOq), LearnMethod::kOq, schedule));
  } else if (id == "6.5") {
    f.title = "Fig. 6.5: LocalState-OQ, type mix switched at episode " +
              std::to_string(options_.switch_at);
    f.switch_at = options_.switch_at;
    schedule.episodes = episodes(LearnMethod::kOq);
    schedule.switch_at = options_.switch_at;
    for (const char* mix : kMixes) {
      schedule.type_mix_after = named_type_mix(mix);
      f.series.push_back(train_series(mix, LearnMethod::kOq, schedule));
    }
  } else {
    throw std::invalid_argument("not a learning-curve figure: " + id);
  }
  return f;
}

std::vector<RunMetrics> FigureLab::test(std::optional<LearnMethod> learner, Discipline discipline,
                                        const std::function<TeamConfig(int run)>& env,
                                        bool leave_rule) {
  const Trained* t = learner ? &trained(*learner) : nullptr;
  std::vector<RunMetrics> out(static_cast<std::size_t>(options_.test_runs));
  const RewardParams price;  // every bar priced alike: the time-cost reward at nominal rates
  run_parallel(out.size(), options_.jobs, [&](std::size_t r) {
    const int run = static_cast<int>(r);
    TeamConfig e = env(run);
    e.discipline = discipline;
    const std::uint64_t seed = test_seed(options_.master_seed, run);
    if (t != nullptr) {
      // The learner keeps the team it was trained in (its rewards and eq. 6.1 others use the
      // nominal rates: the noise is mis-estimation, spec section 3).
      BalkingLearner agent(t->config, t->team, seed);
      agent.set_tables(t->seeds[r % t->seeds.size()].tables);
      agent.set_training(false);
      if (leave_rule) {
        LeaveRuleAgent leaving(agent, price);
        out[r] = test_run(leaving, e, seed, RewardKind::kTimeCost, price);
      } else {
        out[r] = test_run(agent, e, seed, RewardKind::kTimeCost, price);
      }
    } else {
      AlwaysJoin always;
      PolicyAgent agent(std::vector<BalkingPolicy*>(static_cast<std::size_t>(e.boats), &always));
      out[r] = test_run(agent, e, seed, RewardKind::kTimeCost, price);
    }
    return true;
  });
  return out;
}

std::vector<RunMetrics> FigureLab::noisy_oq(double level, bool on_lambda, bool on_mu) {
  const TeamConfig nominal = training_team(LearnMethod::kOq);
  return test(LearnMethod::kOq, nominal.discipline, [&](int run) {
    // One factor U(1 - x, 1 + x) per trial and rate, from the trial's own stream, so every level
    // scales the same draws (spec section 3).
    RngStream noise(derive_seed(test_seed(options_.master_seed, run), "balking/noise"));
    const double u_lambda = noise.uniform01();
    const double u_mu = noise.uniform01();
    TeamConfig e = nominal;
    if (on_lambda) e.arrival_rate_per_s *= 1.0 - level + 2.0 * level * u_lambda;
    if (on_mu) e.service_rate_per_s *= 1.0 - level + 2.0 * level * u_mu;
    return e;
  });
}

std::vector<RunMetrics> FigureLab::queue_blind(double p_observed) {
  const Trained& t = trained(LearnMethod::kOq);
  if (blind_.empty()) {
    blind_.resize(t.seeds.size());
    run_parallel(blind_.size(), options_.jobs, [&](std::size_t k) {
      blind_[k] =
          calibrate_queue_blind(t.config, t.team, t.seeds[k].tables, options_.calibration_episodes,
                                training_seed(options_.master_seed, static_cast<int>(k)));
      return true;
    });
  }
  std::vector<RunMetrics> out(static_cast<std::size_t>(options_.test_runs));
  const RewardParams price;
  run_parallel(out.size(), options_.jobs, [&](std::size_t r) {
    const std::uint64_t seed = test_seed(options_.master_seed, static_cast<int>(r));
    QueueBlindAgent agent(blind_[r % blind_.size()], t.team, seed, p_observed);
    out[r] = test_run(agent, t.team, seed, RewardKind::kTimeCost, price);
    return true;
  });
  return out;
}

BarFigure FigureLab::bars(const std::string& id) {
  BarFigure f;
  f.id = id;
  const TeamConfig nominal = training_team(LearnMethod::kOq);
  const auto same = [&](int) { return nominal; };
  auto metric = [&](const std::vector<RunMetrics>& runs) {
    std::vector<double> v;
    for (const RunMetrics& m : runs) {
      v.push_back(f.metric == "team_reward" ? m.team_reward : m.total_wait_s);
    }
    return v;
  };
  if (id == "7.2a" || id == "7.2b") {
    const bool idle = id == "7.2b";
    f.metric = idle ? "idle_s" : "team_reward";
    f.y_label = idle ? "idle time per test run (s)" : "team reward per test run";
    f.title = std::string("7.2 (future work): the queue observable only in training, ") +
              (idle ? "idle time" : "team reward");
    f.bars.push_back({"FIFO", metric(test(std::nullopt, Discipline::kFifo, same))});
    f.bars.push_back({"LocalState-UQ", metric(test(LearnMethod::kUq, nominal.discipline, same))});
    f.bars.push_back({"LocalState-OQ", metric(test(LearnMethod::kOq, nominal.discipline, same))});
    f.bars.push_back({"OQ, queue seen half the time", metric(queue_blind(0.5))});
    f.bars.push_back({"OQ trained, queue unseen", metric(queue_blind(0.0))});
    f.bars.push_back(
        {"OQ + Leave rule", metric(test(LearnMethod::kOq, nominal.discipline, same, true))});
    return f;
  }
  const std::vector<std::string> ids = figure_ids();
  if (is_curve_figure(id) || std::find(ids.begin(), ids.end(), id) == ids.end()) {
    throw std::invalid_argument("not a bar figure: " + id);
  }
  const int n = std::stoi(id.substr(2));
  // Even figures from 6.10 on and 6.7 / 6.8 show the idle (waiting) time; the rest team reward.
  const bool idle = n == 7 || n == 8 || (n >= 10 && n % 2 == 0);
  f.metric = idle ? "idle_s" : "team_reward";
  f.y_label = idle ? "idle time per test run (s)" : "team reward per test run";
  if (n <= 8) {
    f.title = "Fig. " + id +
              (n == 6   ? ": team reward of the trained models"
               : n == 7 ? ": team waiting time of the trained models"
                        : ": idle time, baselines and trained models");
    if (n == 8) {
      f.bars.push_back({"FIFO", metric(test(std::nullopt, Discipline::kFifo, same))});
      f.bars.push_back({"SJF", metric(test(std::nullopt, Discipline::kSjf, same))});
    }
    for (LearnMethod m : {LearnMethod::kFullState, LearnMethod::kUq, LearnMethod::kOq}) {
      f.bars.push_back({label_of(m), metric(test(m, nominal.discipline, same))});
    }
  } else if (n <= 14) {
    const bool on_lambda = n <= 10 || n >= 13;
    const bool on_mu = n <= 12;
    f.title = "Fig. " + id + ": LocalState-OQ under noise on " +
              (on_lambda && on_mu ? "lambda and mu"
               : on_mu            ? "mu"
                                  : "lambda");
    for (double x : options_.noise_levels) {
      char label[32];
      std::snprintf(label, sizeof label, x == 0.0 ? "main" : "x = %.2g", x);
      f.bars.push_back({label, metric(noisy_oq(x, on_lambda, on_mu))});
    }
  } else {
    f.title = "Fig. " + id + ": LocalState-OQ over the number of test events";
    for (int events : options_.test_events) {
      const auto env = [&](int) {
        TeamConfig e = nominal;
        e.events_per_episode = events;
        // One task per event (spec 2.4): 30 tasks would end a 35-event run after 30 events.
        e.tasks = std::max(e.tasks, events);
        return e;
      };
      f.bars.push_back({std::to_string(events) + " events",
                        metric(test(LearnMethod::kOq, nominal.discipline, env))});
    }
  }
  return f;
}

}  // namespace flotilla::queueing

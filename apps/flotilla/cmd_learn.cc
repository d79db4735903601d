// `flotilla learn balking --method single|fullstate|uq|oq [--episodes N] [--seeds K] [--config F]
// [--switch-at E (--mu-after M | --mix-after MIX)] [--jobs N] [--seed S] -o DIR`: trains the
// balking learners of thesis ch. 6 on K seeds (in parallel, results by seed index, so the output
// does not depend on --jobs) and writes curve.csv, curve_mean.csv, curve.png/.svg (a line with a
// mean +- SEM band per block of episodes) and one Q-table file per seed (docs/balking.md).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/flotilla/balking_settings_arg.h"
#include "apps/flotilla/cli_options.h"
#include "apps/flotilla/command_registry.h"
#include "engine/core/diagnostics.h"
#include "engine/core/parallel_jobs.h"
#include "engine/core/rng.h"
#include "engine/core/run_control.h"
#include "engine/learning/q_table_file.h"
#include "engine/plot/charts.h"
#include "engine/queueing/learners/balking_config.h"
#include "engine/queueing/learners/balking_training.h"
#include "engine/stats/descriptive.h"

namespace flotilla::cli {
namespace {

using namespace flotilla::queueing;

struct LearnOptions {
  std::string method;
  int episodes = 0, seeds = 10, jobs = 1, switch_at = -1, block = 100;
  double mu_after = 0.0;
  std::string mix_after, config, out;
  std::optional<std::uint64_t> seed;
};

std::optional<LearnMethod> parse_method(const std::string& m) {
  if (m == "single") return LearnMethod::kSingle;
  if (m == "fullstate") return LearnMethod::kFullState;
  if (m == "uq") return LearnMethod::kUq;
  if (m == "oq") return LearnMethod::kOq;
  return std::nullopt;
}

std::string csv_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

int learn(const LearnOptions& o) {
  const std::optional<LearnMethod> method = parse_method(o.method);
  if (!method) {
    report_error("learn balking: unknown --method '" + o.method + "' (single, fullstate, uq, oq)");
    return exit_status::kBadInput;
  }
  const std::optional<BalkingSettings> loaded =
      balking_settings_or_report(o.config, "learn balking");
  if (!loaded) return exit_status::kBadInput;
  const BalkingSettings& settings = *loaded;
  TeamConfig team = settings.team;
  if (team.events_per_episode == 0) {
    team.events_per_episode = *method == LearnMethod::kSingle ? 30 : 20;
  }
  const std::string problem = config_problem(team);
  if (!problem.empty()) {
    report_error("learn balking: " + problem);
    return exit_status::kBadInput;
  }
  TrainingSchedule schedule;
  schedule.episodes = o.episodes > 0                    ? o.episodes
                      : settings.episodes > 0           ? settings.episodes
                      : *method == LearnMethod::kSingle ? 10000
                                                        : 5000;
  if ((o.mu_after > 0.0 || !o.mix_after.empty()) && o.switch_at < 0) {
    report_error("learn balking: --mu-after and --mix-after need --switch-at EPISODE");
    return exit_status::kBadInput;
  }
  schedule.switch_at = o.switch_at;
  schedule.service_rate_after = o.mu_after;
  if (!o.mix_after.empty()) {
    schedule.type_mix_after = named_type_mix(o.mix_after);
    if (schedule.type_mix_after.empty() || team.types.size() != 3) {
      std::string names;
      for (const std::string& n : type_mix_names()) names += (names.empty() ? "" : ", ") + n;
      report_error("learn balking: unknown --mix-after '" + o.mix_after + "' (" + names +
                   "; for the three Table 6.1 types)");
      return exit_status::kBadInput;
    }
  }
  const LearnerConfig lc = learner_config(settings, *method);
  const std::uint64_t master = o.seed.value_or(1);
  std::vector<TrainingResult> results(static_cast<std::size_t>(o.seeds));
  run_parallel(results.size(), o.jobs, [&](std::size_t k) {
    results[k] =
        train_learner(lc, team, schedule, derive_seed(master, "learn/seed" + std::to_string(k)));
    return true;
  });
  try {
    std::filesystem::create_directories(o.out);
    const std::string name = method_name(*method);
    std::ofstream curve(o.out + "/curve.csv");
    curve << "episode,seed,reward,balk_pct,fail_pct,idle_s\n";
    for (int e = 0; e < schedule.episodes; ++e) {
      for (std::size_t k = 0; k < results.size(); ++k) {
        const CurvePoint& p = results[k].curve[static_cast<std::size_t>(e)];
        curve << e << "," << k << "," << csv_number(p.reward) << "," << csv_number(p.balk_pct)
              << "," << csv_number(p.fail_pct) << "," << csv_number(p.idle_s) << "\n";
      }
    }
    // Blocks of episodes: each seed's block mean, then mean +- SEM over the seeds.
    std::ofstream mean_csv(o.out + "/curve_mean.csv");
    mean_csv << "first_episode,episodes,seeds,mean_reward,sem_reward\n";
    plot::LineChart chart;
    chart.title = "flotilla learn balking --method " + name;
    chart.x_label = "training episode";
    chart.y_label = "episode reward (mean of " + std::to_string(o.block) + " episodes)";
    if (schedule.switch_at >= 0) chart.x_marks.push_back(schedule.switch_at);
    plot::LineSeries series;
    series.label = name + " (mean +- SEM over " + std::to_string(o.seeds) + " seeds)";
    const int blocks = (schedule.episodes + o.block - 1) / o.block;
    for (int b = 0; b < blocks; ++b) {
      const int first = b * o.block;
      const int last = std::min(schedule.episodes, first + o.block);
      std::vector<double> per_seed;
      for (const TrainingResult& r : results) {
        double s = 0.0;
        for (int e = first; e < last; ++e) s += r.curve[static_cast<std::size_t>(e)].reward;
        per_seed.push_back(s / (last - first));
      }
      const stats::SampleSummary sum = stats::summarize(per_seed);
      mean_csv << first << "," << last - first << "," << per_seed.size() << ","
               << csv_number(sum.mean) << "," << csv_number(sum.sem) << "\n";
      series.x.push_back(first + 0.5 * (last - first));
      series.y.push_back(sum.mean);
      series.band.push_back(sum.sem);
    }
    chart.series.push_back(series);
    plot::draw(chart, o.out + "/curve");
    const learning::ObservationSchema schema = learner_schema(lc, team);
    const learning::ConfigPairs pairs = learner_config_pairs(lc, team);
    for (std::size_t k = 0; k < results.size(); ++k) {
      learning::save_q_tables(o.out + "/q_" + name + "_seed" + std::to_string(k) + ".json",
                              {schema, pairs, results[k].tables});
    }
    std::cout << "learn balking --method " << name << ": " << o.seeds << " seeds x "
              << schedule.episodes << " episodes -> " << o.out << "/curve.csv\n";
  } catch (const std::exception& e) {
    report_error(e.what());
    return exit_status::kBadInput;
  }
  return exit_status::kOk;
}

const CommandRegistration kRegistration(55, [](CLI::App& app) {
  CLI::App* learn_cmd = app.add_subcommand("learn", "Train learners (docs/balking.md)");
  learn_cmd->require_subcommand(1);
  auto o = std::make_shared<LearnOptions>();
  CLI::App* sub = learn_cmd->add_subcommand(
      "balking", "Train the balking learners of thesis ch. 6 on the abstract team model");
  sub->add_option("--method", o->method, "single, fullstate, uq or oq")->required();
  sub->add_option("--episodes", o->episodes,
                  "Training episodes per seed (default 10000 single, "
                  "5000 otherwise)")
      ->check(CLI::Range(1, 10'000'000));
  sub->add_option("--seeds", o->seeds, "Training seeds (default 10)")->check(CLI::Range(1, 10000));
  sub->add_option("--config", o->config, "Balking settings file (YAML, `balking:` section)");
  sub->add_option("--switch-at", o->switch_at, "Episode at which --mu-after / --mix-after apply")
      ->check(CLI::Range(0, 10'000'000));
  sub->add_option("--mu-after", o->mu_after, "Service rate from --switch-at (Figs. 6.3-6.4)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--mix-after", o->mix_after,
                  "Type mix from --switch-at: H100, H80-ML20, H50-ML50, H10-ML90, ML100, uniform");
  sub->add_option("--block", o->block, "Episodes per point of curve_mean.csv and the plot")
      ->check(CLI::Range(1, 1'000'000));
  sub->add_option("-j,--jobs", o->jobs, "Seeds trained in parallel")->check(CLI::Range(1, 1024));
  add_seed_option(*sub, o->seed, "Master seed (default 1)");
  sub->add_option("-o,--out", o->out, "Output folder")->required();
  sub->callback([o] { set_exit_code(learn(*o)); });
});

}  // namespace
}  // namespace flotilla::cli

// `flotilla experiment balking --table 6.2|6.3 | --figure 6.1..6.16 | --all [--runs N]
// [--episodes N] [--seeds K] [--q-tables DIR] [--config F] [--jobs N] [--seed S] -o DIR`: the
// thesis' Tables 6.2 (dynamic threshold, SJF, FIFO) and 6.3 (dynamic threshold, QL-Single Boat,
// QL-All Boats) on the abstract team model, every row on the same run seeds (common random
// numbers), writing runs.csv, table6_x.csv, report.md (ours beside the thesis' values, Welch
// t-tests, the orderings the thesis reports) and a bar chart (PNG, SVG); and its Figs. 6.1-6.16
// (cmd_experiment_balking_figures.h). --all: both tables (in table6_2/, table6_3/) and every
// figure, one report.md.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "apps/flotilla/balking_settings_arg.h"
#include "apps/flotilla/cli_options.h"
#include "apps/flotilla/cmd_experiment_balking_figures.h"
#include "apps/flotilla/command_registry.h"
#include "engine/core/diagnostics.h"
#include "engine/core/parallel_jobs.h"
#include "engine/core/rng.h"
#include "engine/core/run_control.h"
#include "engine/plot/charts.h"
#include "engine/queueing/learners/balking_config.h"
#include "engine/queueing/learners/balking_training.h"
#include "engine/stats/descriptive.h"
#include "engine/stats/t_test.h"

namespace flotilla::cli {
namespace {

using namespace flotilla::queueing;

struct BalkingExperimentOptions {
  std::string table, figure, config, out, q_tables;
  bool all = false;
  std::optional<int> runs, episodes;  // defaults: 20 runs (tables) / 30 (figures); the spec's
  int jobs = 1, seeds = 10, block = 100;
  double noise_lambda = 0.0, noise_mu = 0.0;  // tables: uniform noise on the true rates
  std::optional<std::uint64_t> seed;
};

// One row of a thesis table: its printed values (Tables 6.2-6.3, docs/balking.md section 4).
struct ThesisRow {
  std::string name;
  double wait_s, balk_pct, fail_pct;
};

struct Row {
  ThesisRow thesis;
  std::vector<RunMetrics> runs;
};

std::string fmt(double v, int digits = 1) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::vector<double> column(const Row& r, double RunMetrics::*field) {
  std::vector<double> out;
  for (const RunMetrics& m : r.runs) out.push_back(m.*field);
  return out;
}

std::string t_test_text(const Row& a, const Row& b) {
  const auto t = stats::welch_t_test(column(a, &RunMetrics::total_wait_s),
                                     column(b, &RunMetrics::total_wait_s));
  if (!t) return "n/a";
  char buf[96];
  std::snprintf(buf, sizeof buf, "t = %.2f, df = %.1f, p = %.3g (%s)", t->t, t->df, t->p,
                stats::significant(t) ? "significant" : "not significant");
  return buf;
}

// Table `table` ("6.2" or "6.3") into the folder `out`; its report is appended to `report`.
int run_table(const BalkingExperimentOptions& o, const BalkingSettings& settings,
              const std::string& table, const std::string& out, std::string& report) {
  const int run_count = o.runs.value_or(20);
  const int train_episodes = settings.episodes > 0 ? settings.episodes : o.episodes.value_or(10000);
  TeamConfig team = settings.team;
  if (team.events_per_episode == 0) team.events_per_episode = 30;
  const std::string problem = config_problem(team);
  if (!problem.empty()) {
    report_error("experiment balking: " + problem);
    return exit_status::kBadInput;
  }
  const std::uint64_t master = o.seed.value_or(1);
  const bool t62 = table == "6.2";
  std::vector<Row> rows;
  if (t62) {
    rows = {{{"Dynamic Thresh.", 139, 34, 14}, {}},
            {{"SJF", 256, 0, 0}, {}},
            {{"FIFO", 356, 0, 0}, {}}};
  } else {
    rows = {{{"Dynamic Thresh.", 139, 34, 14}, {}},
            {{"QL-Single Boat", 163, 28, 9}, {}},
            {{"QL-All Boats", 209, 10, 1}, {}}};
  }
  // 6.3: the single learner of 6.2.2 trained once (seed "train" under the master seed).
  std::vector<learning::QTable> learned;
  const LearnerConfig single = learner_config(settings, LearnMethod::kSingle);
  if (!t62) {
    TrainingSchedule schedule;
    schedule.episodes = train_episodes;
    learned = train_learner(single, team, schedule, derive_seed(master, "experiment/train")).tables;
  }
  const RewardParams price;  // the reward column prices every run alike (time cost)
  for (Row& r : rows) r.runs.resize(static_cast<std::size_t>(run_count));
  const std::size_t jobs = rows.size() * static_cast<std::size_t>(run_count);
  run_parallel(jobs, o.jobs, [&](std::size_t j) {
    const std::size_t row = j / static_cast<std::size_t>(run_count);
    const std::size_t run = j % static_cast<std::size_t>(run_count);
    const std::uint64_t seed = derive_seed(master, "experiment/run" + std::to_string(run));
    TeamConfig t = team;
    // The policies keep the nominal mu (eq. 6.1's, the learner's): the noise is mis-estimation.
    DynamicThreshold dt(settings.dt_alpha, settings.dt_beta, t.service_rate_per_s,
                        settings.dt_cost);
    if (o.noise_lambda > 0.0 || o.noise_mu > 0.0) {
      // One factor U(1 - x, 1 + x) per run and rate (spec section 3), the same for every row.
      RngStream noise(derive_seed(seed, "balking/noise"));
      const double u_lambda = noise.uniform01();
      const double u_mu = noise.uniform01();
      t.arrival_rate_per_s *= 1.0 - o.noise_lambda + 2.0 * o.noise_lambda * u_lambda;
      t.service_rate_per_s *= 1.0 - o.noise_mu + 2.0 * o.noise_mu * u_mu;
    }
    AlwaysJoin always;
    RunMetrics m;
    if (row == 0 || t62) {
      BalkingPolicy* p = row == 0 ? static_cast<BalkingPolicy*>(&dt) : &always;
      if (t62 && row == 1) t.discipline = Discipline::kSjf;
      if (t62 && row == 2) t.discipline = Discipline::kFifo;
      PolicyAgent agent(std::vector<BalkingPolicy*>(static_cast<std::size_t>(t.boats), p));
      m = test_run(agent, t, seed, RewardKind::kTimeCost, price);
    } else {
      BalkingLearner agent(single, team, seed);  // nominal rates, as eq. 6.1 above
      agent.set_tables(learned);
      agent.set_training(false);
      agent.set_all_boats_learned(row == 2);
      m = test_run(agent, t, seed, RewardKind::kTimeCost, price);
    }
    rows[row].runs[run] = m;
    return true;
  });

  const std::string stem = t62 ? "table6_2" : "table6_3";
  try {
    std::filesystem::create_directories(out);
    std::ofstream runs(out + "/runs.csv");
    runs << "row,run,requests,total_wait_s,balk_pct,fail_pct,team_reward\n";
    for (const Row& r : rows) {
      for (std::size_t i = 0; i < r.runs.size(); ++i) {
        const RunMetrics& m = r.runs[i];
        runs << r.thesis.name << "," << i << "," << m.requests << "," << fmt(m.total_wait_s, 6)
             << "," << fmt(m.balk_pct, 6) << "," << fmt(m.fail_pct, 6) << ","
             << fmt(m.team_reward, 6) << "\n";
      }
    }
    std::ofstream csv(out + "/" + stem + ".csv");
    csv << "row,requests,total_wait_s,total_wait_sem,thesis_total_wait_s,balk_pct,"
           "thesis_balk_pct,fail_pct,thesis_fail_pct\n";
    std::ostringstream md;
    md << "# Table " << table << " on the abstract team model\n\n"
       << "`flotilla experiment balking --table " << table << " --runs " << run_count
       << "`, master seed " << master << ": " << team.boats << " boats, " << team.tasks
       << " tasks, lambda = " << team.arrival_rate_per_s << ", mu = " << team.service_rate_per_s
       << ", " << team.events_per_episode << " events per run, every row on the same " << run_count
       << " run seeds";
    if (o.noise_lambda > 0.0 || o.noise_mu > 0.0) {
      md << ", the true lambda and mu of each run scaled by U(1 - x, 1 + x) with x = "
         << o.noise_lambda << " and " << o.noise_mu << " (the policies keep the nominal rates)";
    }
    md << ". Ours: mean +- SEM; thesis: the printed value (Raeissi 2018).\n\n"
       << "| row | # Req | Total w.t. (s) | thesis | %Balking | thesis | %Failure | thesis |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    plot::PointChart chart;
    chart.title = "Table " + table + ": total waiting time per run";
    chart.y_label = "total waiting time (s)";
    plot::PointSeries ours{"ours (mean +- SEM)", {}, {}}, thesis{"thesis", {}, {}};
    std::vector<stats::SampleSummary> wait(rows.size()), balk(rows.size()), fail(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      wait[i] = stats::summarize(column(r, &RunMetrics::total_wait_s));
      balk[i] = stats::summarize(column(r, &RunMetrics::balk_pct));
      fail[i] = stats::summarize(column(r, &RunMetrics::fail_pct));
      double req = 0.0;
      for (const RunMetrics& m : r.runs) req += m.requests;
      req /= static_cast<double>(r.runs.size());
      csv << r.thesis.name << "," << fmt(req, 2) << "," << fmt(wait[i].mean, 3) << ","
          << fmt(wait[i].sem, 3) << "," << r.thesis.wait_s << "," << fmt(balk[i].mean, 3) << ","
          << r.thesis.balk_pct << "," << fmt(fail[i].mean, 3) << "," << r.thesis.fail_pct << "\n";
      md << "| " << r.thesis.name << " | " << fmt(req, 0) << " | " << fmt(wait[i].mean) << " +- "
         << fmt(wait[i].sem) << " | " << r.thesis.wait_s << " | " << fmt(balk[i].mean) << " +- "
         << fmt(balk[i].sem) << " | " << r.thesis.balk_pct << " | " << fmt(fail[i].mean) << " +- "
         << fmt(fail[i].sem) << " | " << r.thesis.fail_pct << " |\n";
      chart.categories.push_back(r.thesis.name);
      ours.y.push_back(wait[i].mean);
      ours.err.push_back(wait[i].sem);
      thesis.y.push_back(r.thesis.wait_s);
      thesis.err.push_back(0.0);
    }
    chart.series = {ours, thesis};
    md << "\nWelch t-tests on the total waiting time (alpha = 0.05):\n\n"
       << "- " << rows[0].thesis.name << " vs " << rows[1].thesis.name << ": "
       << t_test_text(rows[0], rows[1]) << "\n"
       << "- " << rows[0].thesis.name << " vs " << rows[2].thesis.name << ": "
       << t_test_text(rows[0], rows[2]) << "\n"
       << "- " << rows[1].thesis.name << " vs " << rows[2].thesis.name << ": "
       << t_test_text(rows[1], rows[2]) << "\n\nOrderings the thesis reports:\n\n";
    auto check = [&](bool holds, const std::string& what) {
      md << "- " << (holds ? "holds" : "DIFFERS") << ": " << what << "\n";
    };
    if (t62) {
      check(wait[0].mean < wait[1].mean && wait[1].mean < wait[2].mean,
            "total waiting time DT < SJF < FIFO (ours " + fmt(wait[0].mean) + " < " +
                fmt(wait[1].mean) + " < " + fmt(wait[2].mean) + ")");
    } else {
      check(fail[2].mean < fail[1].mean && fail[1].mean < fail[0].mean,
            "%Failure QL-All < QL-Single < DT (ours " + fmt(fail[2].mean) + " < " +
                fmt(fail[1].mean) + " < " + fmt(fail[0].mean) + ")");
      check(wait[0].mean < wait[1].mean && wait[1].mean < wait[2].mean,
            "total waiting time DT < QL-Single < QL-All (ours " + fmt(wait[0].mean) + " < " +
                fmt(wait[1].mean) + " < " + fmt(wait[2].mean) + ")");
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double d = balk[i].mean - rows[i].thesis.balk_pct;
      check(std::abs(d) <= 10.0, rows[i].thesis.name +
                                     " %Balking within +-10 points of the "
                                     "thesis (ours - thesis = " +
                                     fmt(d) + ")");
    }
    if (!t62) {
      md << "\nThe single learner was trained for " << train_episodes
         << " episodes with the literal 6.2.2 rewards (join 1/(N_q+1), balk -2 / +0.3); "
            "docs/balking.md explains why these rewards learn (almost) always-join, which is "
            "why QL-All comes out near FIFO rather than at the thesis' 10 % balking.\n";
    }
    std::ofstream(out + "/report.md") << md.str();
    plot::draw(chart, out + "/" + stem);
    report += md.str();
  } catch (const std::exception& e) {
    report_error(e.what());
    return exit_status::kBadInput;
  }
  return exit_status::kOk;
}

// The ids of --figure: one id or a comma-separated list, each 6.1 ... 6.16, 7.2a or 7.2b.
std::optional<std::vector<std::string>> parse_figures(const std::string& text) {
  std::vector<std::string> ids;
  std::stringstream ss(text);
  std::string id;
  const std::vector<std::string> known = figure_ids();
  while (std::getline(ss, id, ',')) {
    if (std::find(known.begin(), known.end(), id) == known.end()) return std::nullopt;
    ids.push_back(id);
  }
  if (ids.empty()) return std::nullopt;
  return ids;
}

int run_figures(const BalkingExperimentOptions& o, const BalkingSettings& settings,
                const std::vector<std::string>& ids, std::string& report) {
  FigureOptions fo;
  fo.training_seeds = o.seeds;
  fo.test_runs = o.runs.value_or(30);
  fo.episodes = o.episodes.value_or(0);
  fo.jobs = o.jobs;
  fo.master_seed = o.seed.value_or(1);
  fo.q_table_dir = o.q_tables;
  FigureLab lab(settings, fo);
  std::ostringstream md;
  md << "# Figures " << ids.front() << (ids.size() > 1 ? " ... " + ids.back() : "")
     << " on the abstract team model\n\nMaster seed " << fo.master_seed
     << "; learning curves: " << fo.training_seeds << " training seeds, "
     << lab.episodes(LearnMethod::kOq) << " episodes (single learner "
     << lab.episodes(LearnMethod::kSingle) << "), mean +- SEM over the seeds per block of "
     << o.block << " episodes; bars: " << fo.test_runs << " greedy test runs of "
     << lab.training_team(LearnMethod::kOq).events_per_episode
     << " events on the same run seeds for every bar (test run r uses the tables of training "
        "seed r mod "
     << fo.training_seeds << "), "
     << (o.q_tables.empty() ? "learners trained here" : "learners loaded from " + o.q_tables)
     << ". Team reward: the time-cost reward of spec 2.8 at the nominal rates for every bar; idle "
        "time: the sum of the sojourns (spec 2.5).\n\n";
  try {
    std::filesystem::create_directories(o.out);
    md << write_balking_figures(lab, ids, o.block, o.out);
  } catch (const LoadError& e) {
    for (const Diagnostic& d : e.diagnostics()) std::cerr << d.format() << "\n";
    report_error("experiment balking: --q-tables " + o.q_tables +
                 ": the Q-tables cannot be used: fix the errors above");
    return exit_status::kBadInput;
  } catch (const std::exception& e) {
    report_error(e.what());
    return exit_status::kBadInput;
  }
  report += md.str();
  return exit_status::kOk;
}

int run_balking_experiment(const BalkingExperimentOptions& o) {
  const int chosen = (o.table.empty() ? 0 : 1) + (o.figure.empty() ? 0 : 1) + (o.all ? 1 : 0);
  if (chosen != 1) {
    report_error("experiment balking: give one of --table 6.2|6.3, --figure 6.1...6.16, --all");
    return exit_status::kBadInput;
  }
  if (!o.table.empty() && o.table != "6.2" && o.table != "6.3") {
    report_error("experiment balking: --table must be 6.2 or 6.3");
    return exit_status::kBadInput;
  }
  std::vector<std::string> ids;
  if (!o.figure.empty()) {
    const auto parsed = parse_figures(o.figure);
    if (!parsed) {
      report_error("experiment balking: --figure '" + o.figure +
                   "' is not 6.1 ... 6.16, 7.2a, 7.2b (or a comma-separated list of them)");
      return exit_status::kBadInput;
    }
    ids = *parsed;
  }
  if (o.all) ids = figure_ids();
  if (!o.q_tables.empty() && !std::filesystem::is_directory(o.q_tables)) {
    report_error("experiment balking: --q-tables '" + o.q_tables + "' is not a folder");
    return exit_status::kBadInput;
  }
  const std::optional<BalkingSettings> loaded =
      balking_settings_or_report(o.config, "experiment balking");
  if (!loaded) return exit_status::kBadInput;
  std::string report;
  if (!o.table.empty()) {
    const int rc = run_table(o, *loaded, o.table, o.out, report);
    if (rc != exit_status::kOk) return rc;
    std::cout << report;
    return rc;
  }
  if (o.all) {
    for (const char* table : {"6.2", "6.3"}) {
      std::string section;
      const std::string dir = std::string(table) == "6.2" ? "table6_2" : "table6_3";
      const int rc = run_table(o, *loaded, table, o.out + "/" + dir, section);
      if (rc != exit_status::kOk) return rc;
      // The table's headings move one level down under the figures' report.
      report += "#" + section + "\n";
    }
  }
  std::string figures;
  const int rc = run_figures(o, *loaded, ids, figures);
  if (rc != exit_status::kOk) return rc;
  report = figures + report;
  try {
    std::ofstream md(o.out + "/report.md");
    md << report;
    if (!md) throw std::runtime_error("cannot write '" + o.out + "/report.md'");
  } catch (const std::exception& e) {
    report_error(e.what());
    return exit_status::kBadInput;
  }
  std::cout << report;
  return exit_status::kOk;
}

// Hooks under `flotilla experiment` (registered after it, order 40).
const CommandRegistration kRegistration(41, [](CLI::App& app) {
  CLI::App* experiment = app.get_subcommand("experiment");
  auto o = std::make_shared<BalkingExperimentOptions>();
  CLI::App* sub = experiment->add_subcommand(
      "balking",
      "Thesis Tables 6.2 / 6.3 and Figs. 6.1-6.16 on the abstract balking model (docs/balking.md)");
  sub->add_option("--table", o->table, "6.2 or 6.3");
  sub->add_option("--figure", o->figure,
                  "6.1 ... 6.16, 7.2a / 7.2b (the queue observable only in training: team "
                  "reward / idle time), or a comma-separated list");
  sub->add_flag("--all", o->all, "Both tables and every figure (7.2a and 7.2b included)");
  sub->add_option("--runs", o->runs,
                  "Runs per table row (default 20) / test runs per bar (default 30), as the thesis")
      ->check(CLI::Range(2, 1'000'000));
  sub->add_option("--episodes", o->episodes,
                  "Training episodes (default 10000 single learner, 5000 the 6.3 learners)")
      ->check(CLI::Range(1, 10'000'000));
  sub->add_option("--seeds", o->seeds, "Training seeds of the figures (default 10)")
      ->check(CLI::Range(1, 10000));
  sub->add_option("--block", o->block, "Episodes per point of the learning curves (default 100)")
      ->check(CLI::Range(1, 1'000'000));
  sub->add_option("--noise-lambda", o->noise_lambda,
                  "Tables: each run's true arrival rate times U(1 - x, 1 + x) (default 0)")
      ->check(CLI::Range(0.0, 0.95));
  sub->add_option("--noise-mu", o->noise_mu,
                  "Tables: each run's true service rate times U(1 - x, 1 + x) (default 0)")
      ->check(CLI::Range(0.0, 0.95));
  sub->add_option("--q-tables", o->q_tables,
                  "Figures 6.6-6.16: load the learners from this folder of `learn balking` "
                  "files (q_<method>_seed<k>.json) instead of training them");
  sub->add_option("--config", o->config, "Balking settings file (YAML, `balking:` section)");
  sub->add_option("-j,--jobs", o->jobs, "Runs in parallel")->check(CLI::Range(1, 1024));
  add_seed_option(*sub, o->seed, "Master seed (default 1)");
  sub->add_option("-o,--out", o->out, "Output folder")->required();
  sub->callback([o] { set_exit_code(run_balking_experiment(*o)); });
});

}  // namespace
}  // namespace flotilla::cli

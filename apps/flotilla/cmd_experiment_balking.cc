// `flotilla experiment balking --table 6.2|6.3 [--runs N] [--episodes N] [--config F] [--jobs N]
// [--seed S] -o DIR`: the thesis' Tables 6.2 (dynamic threshold, SJF, FIFO) and 6.3 (dynamic
// threshold, QL-Single Boat, QL-All Boats) on the abstract team model, every row on the same run
// seeds (common random numbers); writes runs.csv, table6_x.csv, report.md (ours beside the
// thesis' values, Welch t-tests, the orderings the thesis reports) and a bar chart (PNG, SVG).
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
  std::string table, config, out;
  int runs = 20, jobs = 1, episodes = 10000;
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

int run_balking_experiment(const BalkingExperimentOptions& o) {
  if (o.table != "6.2" && o.table != "6.3") {
    report_error("experiment balking: --table must be 6.2 or 6.3 (figures are not implemented)");
    return exit_status::kBadInput;
  }
  const std::optional<BalkingSettings> loaded =
      balking_settings_or_report(o.config, "experiment balking");
  if (!loaded) return exit_status::kBadInput;
  const BalkingSettings& settings = *loaded;
  TeamConfig team = settings.team;
  if (team.events_per_episode == 0) team.events_per_episode = 30;
  const std::string problem = config_problem(team);
  if (!problem.empty()) {
    report_error("experiment balking: " + problem);
    return exit_status::kBadInput;
  }
  const std::uint64_t master = o.seed.value_or(1);
  const bool t62 = o.table == "6.2";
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
    schedule.episodes = settings.episodes > 0 ? settings.episodes : o.episodes;
    learned = train_learner(single, team, schedule, derive_seed(master, "experiment/train")).tables;
  }
  const RewardParams price;  // the reward column prices every run alike (time cost)
  for (Row& r : rows) r.runs.resize(static_cast<std::size_t>(o.runs));
  const std::size_t jobs = rows.size() * static_cast<std::size_t>(o.runs);
  run_parallel(jobs, o.jobs, [&](std::size_t j) {
    const std::size_t row = j / static_cast<std::size_t>(o.runs);
    const std::size_t run = j % static_cast<std::size_t>(o.runs);
    const std::uint64_t seed = derive_seed(master, "experiment/run" + std::to_string(run));
    TeamConfig t = team;
    DynamicThreshold dt(settings.dt_alpha, settings.dt_beta, t.service_rate_per_s,
                        settings.dt_cost);
    AlwaysJoin always;
    RunMetrics m;
    if (row == 0 || t62) {
      BalkingPolicy* p = row == 0 ? static_cast<BalkingPolicy*>(&dt) : &always;
      if (t62 && row == 1) t.discipline = Discipline::kSjf;
      if (t62 && row == 2) t.discipline = Discipline::kFifo;
      PolicyAgent agent(std::vector<BalkingPolicy*>(static_cast<std::size_t>(t.boats), p));
      m = test_run(agent, t, seed, RewardKind::kTimeCost, price);
    } else {
      BalkingLearner agent(single, t, seed);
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
    std::filesystem::create_directories(o.out);
    std::ofstream runs(o.out + "/runs.csv");
    runs << "row,run,requests,total_wait_s,balk_pct,fail_pct,team_reward\n";
    for (const Row& r : rows) {
      for (std::size_t i = 0; i < r.runs.size(); ++i) {
        const RunMetrics& m = r.runs[i];
        runs << r.thesis.name << "," << i << "," << m.requests << "," << fmt(m.total_wait_s, 6)
             << "," << fmt(m.balk_pct, 6) << "," << fmt(m.fail_pct, 6) << ","
             << fmt(m.team_reward, 6) << "\n";
      }
    }
    std::ofstream csv(o.out + "/" + stem + ".csv");
    csv << "row,requests,total_wait_s,total_wait_sem,thesis_total_wait_s,balk_pct,"
           "thesis_balk_pct,fail_pct,thesis_fail_pct\n";
    std::ostringstream md;
    md << "# Table " << o.table << " on the abstract team model\n\n"
       << "`flotilla experiment balking --table " << o.table << " --runs " << o.runs
       << "`, master seed " << master << ": " << team.boats << " boats, " << team.tasks
       << " tasks, lambda = " << team.arrival_rate_per_s << ", mu = " << team.service_rate_per_s
       << ", " << team.events_per_episode << " events per run, every row on the same " << o.runs
       << " run seeds. Ours: mean +- SEM; thesis: the printed value (Raeissi 2018).\n\n"
       << "| row | # Req | Total w.t. (s) | thesis | %Balking | thesis | %Failure | thesis |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    plot::PointChart chart;
    chart.title = "Table " + o.table + ": total waiting time per run";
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
      md << "\nThe single learner was trained for "
         << (settings.episodes > 0 ? settings.episodes : o.episodes)
         << " episodes with the literal 6.2.2 rewards (join 1/(N_q+1), balk -2 / +0.3); "
            "docs/balking.md explains why these rewards learn (almost) always-join, which is "
            "why QL-All comes out near FIFO rather than at the thesis' 10 % balking.\n";
    }
    std::ofstream(o.out + "/report.md") << md.str();
    plot::draw(chart, o.out + "/" + stem);
    std::cout << md.str();
  } catch (const std::exception& e) {
    report_error(e.what());
    return exit_status::kBadInput;
  }
  return exit_status::kOk;
}

// Hooks under `flotilla experiment` (registered after it, order 40).
const CommandRegistration kRegistration(41, [](CLI::App& app) {
  CLI::App* experiment = app.get_subcommand("experiment");
  auto o = std::make_shared<BalkingExperimentOptions>();
  CLI::App* sub = experiment->add_subcommand(
      "balking", "Thesis Tables 6.2 / 6.3 on the abstract balking model (docs/balking.md)");
  sub->add_option("--table", o->table, "6.2 or 6.3")->required();
  sub->add_option("--runs", o->runs, "Runs per row (default 20, as the thesis)")
      ->check(CLI::Range(2, 1'000'000));
  sub->add_option("--episodes", o->episodes, "Training episodes of the 6.3 single learner")
      ->check(CLI::Range(1, 10'000'000));
  sub->add_option("--config", o->config, "Balking settings file (YAML, `balking:` section)");
  sub->add_option("-j,--jobs", o->jobs, "Runs in parallel")->check(CLI::Range(1, 1024));
  add_seed_option(*sub, o->seed, "Master seed (default 1)");
  sub->add_option("-o,--out", o->out, "Output folder")->required();
  sub->callback([o] { set_exit_code(run_balking_experiment(*o)); });
});

}  // namespace
}  // namespace flotilla::cli

// The experiments behind thesis Figs. 6.1-6.16 on the abstract team model (spec section 3):
// learning curves (6.1 single learner; 6.2 FullState / UQ / OQ; 6.3-6.4 OQ with the service rate
// switched at episode 2150; 6.5 OQ with the type mix switched there) and greedy test runs of the
// trained learners beside the baselines (6.6-6.8), under noise on lambda and/or mu (6.9-6.14) and
// over the number of test events (6.15-6.16); and, beyond the thesis (its 7.2), "7.2a" / "7.2b":
// team reward / idle time of LocalState-OQ with the queue observable only in training
// (queue_blind.h) and of OQ with the Leave action (leave_rule.h) beside FIFO, UQ and OQ, on the
// same seeds. Training seeds and test runs are by
// index, so the results do not depend on the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/queueing/learners/balking_config.h"
#include "engine/queueing/learners/balking_training.h"
#include "engine/queueing/learners/queue_blind.h"

namespace flotilla::queueing {

struct FigureOptions {
  int training_seeds = 10;  // learning curves: mean +- SEM over these seeds
  int test_runs = 30;       // Figs. 6.6-6.16: greedy test trials per bar (l. 1056, 1119)
  int episodes = 0;         // 0: the spec's 10000 (single) / 5000 (the 6.3 learners)
  int switch_at = 2150;     // Figs. 6.3-6.5
  int jobs = 1;
  std::uint64_t master_seed = 1;
  std::vector<double> noise_levels = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5};  // Figs. 6.9-6.14
  std::vector<int> test_events = {20, 25, 30, 35};                    // Figs. 6.15-6.16
  // Where the trained learners come from: empty: trained here; else the folder of
  // `flotilla learn balking` files q_<method>_seed<k>.json (checked against the schema and the
  // configuration; a mismatch throws LoadError naming the file).
  std::string q_table_dir;
  int calibration_episodes = 2000;  // queue-blind policy (7.2a / 7.2b), per training seed
};

// One series of a learning curve: the episode reward of every training seed.
struct CurveSeries {
  std::string label;
  std::vector<std::vector<double>> reward;  // [seed][episode]
};

struct CurveFigure {
  std::string id, title, y_label;
  int switch_at = -1;  // -1: no switch
  std::vector<CurveSeries> series;
};

// One bar of a bar figure: the metric of each test run.
struct Bar {
  std::string label;
  std::vector<double> runs;
};

struct BarFigure {
  std::string id, title, y_label, metric;  // metric: "team_reward" or "idle_s"
  std::vector<Bar> bars;
};

// Mean +- SEM over seeds of each seed's mean over blocks of `block` episodes.
struct CurveBlock {
  int first_episode = 0, episodes = 0;
  double mean = 0.0, sem = 0.0;
};
std::vector<CurveBlock> block_curve(const CurveSeries& s, int block);
// The mean over seeds of the episodes [first, last).
double window_mean(const CurveSeries& s, int first, int last);

// The figure ids "6.1" ... "6.16", then "7.2a", "7.2b".
std::vector<std::string> figure_ids();
bool is_curve_figure(const std::string& id);

// Computes figures, training each learner once for all of them (or loading it).
class FigureLab {
 public:
  FigureLab(BalkingSettings settings, FigureOptions options);

  CurveFigure curve(const std::string& id);  // 6.1 - 6.5
  BarFigure bars(const std::string& id);     // 6.6 - 6.16, 7.2a, 7.2b

  const FigureOptions& options() const { return options_; }
  int episodes(LearnMethod m) const;
  // The team model of the learners' training (20 events; 30 for the single learner).
  TeamConfig training_team(LearnMethod m) const;

 private:
  struct Trained {
    LearnerConfig config;
    TeamConfig team;
    std::vector<TrainingResult> seeds;
  };
  const Trained& trained(LearnMethod m);
  CurveSeries train_series(const std::string& label, LearnMethod m,
                           const TrainingSchedule& schedule);
  // Test runs of a trained learner (greedy), or of always-join under `discipline` when `learner`
  // is empty, in the environment `env(run)` of each run.
  // `leave_rule`: the learner's boats may also leave the queue (leave_rule.h).
  std::vector<RunMetrics> test(std::optional<LearnMethod> learner, Discipline discipline,
                               const std::function<TeamConfig(int run)>& env,
                               bool leave_rule = false);
  std::vector<RunMetrics> noisy_oq(double level, bool on_lambda, bool on_mu);
  std::vector<RunMetrics> queue_blind(double p_observed);

  BalkingSettings settings_;
  FigureOptions options_;
  std::map<LearnMethod, Trained> trained_;
  std::vector<QueueBlindModel> blind_;  // per training seed, calibrated on first use
};

}  // namespace flotilla::queueing

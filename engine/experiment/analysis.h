// The statistics of an experiment's runs, per configuration: for each gain the thesis' per-seed
// gain over the configuration's usable seeds (every condition completed, and `keep` holds; spare
// seeds stand in for the others, in order), its mean and SEM, the means of the metric
// per condition, Welch and paired t-tests and the significance rule; for each mean its value.
// Runs that did not complete are counted and listed, never scored.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/experiment/output_dir.h"
#include "engine/stats/t_test.h"

namespace flotilla::experiment {

struct GainResult {
  std::string name;
  std::size_t pairs = 0;  // seeds where both conditions completed
  double mean_standard = 0.0, mean_interrupt = 0.0;
  double gain = 0.0, gain_sem = 0.0;  // percent, percentage points
  std::optional<stats::TTestResult> welch, paired;
  bool significant = false;  // Welch at alpha 0.05 (the thesis' t-test, literal reading)
};

struct MeanResult {
  std::string name;
  std::size_t n = 0;
  double mean = 0.0, sd = 0.0;
};

struct ConfigResult {
  std::string id;
  // The seeds scored (the first `repetitions` usable ones, in seed order), and the seeds before
  // the last of them that were not usable and so were re-drawn (with why, "3: std stranded: ...").
  std::vector<long long> seeds;
  std::vector<std::string> redrawn;
  std::vector<GainResult> gains;  // as ExperimentSpec::gains
  std::vector<MeanResult> means;  // as ExperimentSpec::means
  // The value of a gain or mean by name (nullopt when unknown or without data).
  std::optional<double> value(const std::string& quantity) const;
  const GainResult* gain(const std::string& name) const;
};

struct Analysis {
  std::vector<ConfigResult> configs;  // as ExperimentSpec::configurations
  std::size_t jobs = 0, runs = 0, completed = 0;
  std::vector<std::string> not_completed;  // "id: end_reason", in job order
};

Analysis analyze(const ExperimentSpec& e, const std::vector<Job>& jobs, const RunsByJob& runs);

}  // namespace flotilla::experiment

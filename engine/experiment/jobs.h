// The jobs of an experiment: one per configuration x condition x seed (the repetitions' seeds,
// then the spare seeds), numbered in report order
// (configuration, then condition, then seed), what each one runs (scenario + overrides + seed),
// and which of them a shard K/N takes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/experiment/experiment_spec.h"
#include "engine/mission/scenario_run.h"

namespace flotilla::experiment {

struct Job {
  std::size_t index = 0;  // position in all_jobs()
  std::size_t configuration = 0, condition = 0;
  long long seed = 0;
  std::string id;  // "3-20-10/standard/7"
};

std::vector<Job> all_jobs(const ExperimentSpec& e);

// The scenario a job runs and its overrides (the experiment's `set`, then each factor's level, then
// the condition's, each above the one before), with the job's seed.
struct JobScenario {
  std::string path;
  mission::RunOverrides overrides;
};
JobScenario job_scenario(const ExperimentSpec& e, const Job& job);

// `--shard K/N` (1 <= K <= N): the jobs whose index is K-1 modulo N, so every shard gets a share of
// every configuration. Throws std::invalid_argument for a bad text ("shard must be K/N ...").
struct Shard {
  int k = 1, n = 1;
  bool takes(std::size_t job_index) const {
    return static_cast<int>(job_index % static_cast<std::size_t>(n)) == k - 1;
  }
};
Shard parse_shard(const std::string& text);

// Loads the scenario of every configuration x condition once (first seed), so a bad override or
// scenario is reported, located, before any job runs. Throws LoadError with every problem.
void check_scenarios(const ExperimentSpec& e);

}  // namespace flotilla::experiment

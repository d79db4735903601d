// An experiment (docs/experiments.md): a base scenario, factors whose levels are sets of scenario
// overrides, the configurations (one level per factor), the compared conditions (plan + execution
// model, also overrides), repetitions with seeds paired across conditions, and what to compute:
// gains between two conditions, means of one condition, and the shape checks of the report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/world/scenario_overrides.h"

namespace flotilla::experiment {

inline constexpr const char* kExperimentFormat = "flotilla-experiment/1";

struct Level {
  std::string name;
  std::string scenario;  // resolved path; empty: keep the one from above
  world::ScenarioOverrides set;
};

struct Factor {
  std::string name;
  std::vector<Level> levels;
};

// One configuration: a level index per factor; its id is the level names joined with '-'
// ("3-20-10"), the thesis' row key.
struct Configuration {
  std::string id;
  std::vector<std::size_t> levels;
};

struct Condition {
  std::string name;
  world::ScenarioOverrides set;
};

// (v_standard - v_interrupt) / max * 100 per seed on `metric` (a runs.csv column).
struct GainSpec {
  std::string name;
  std::string metric;
  std::string standard, interrupt;  // condition names
  std::size_t standard_index = 0, interrupt_index = 0;
};

// The mean of `metric` over the completed runs of one condition (e.g. Table 5.1's #rec).
struct MeanSpec {
  std::string name;
  std::string metric;
  std::string condition;
  std::size_t condition_index = 0;
};

enum class CheckKind { kWithin, kRisesWith, kNotLess, kNotSignificant, kGreater };

// A shape check of the report (docs/experiments.md, "Shape checks").
struct CheckSpec {
  CheckKind kind = CheckKind::kWithin;
  std::string quantity;  // a gain or mean name
  std::string other;     // kNotLess, kGreater: the quantity compared against
  std::string factor;    // kRisesWith
  double points = 10.0;  // kWithin
  int at_least = -1;     // rows (or pairs) that must hold; -1: all
  std::string text;      // what it checks, for the report
};

struct ExperimentSpec {
  std::string path;  // the experiment file
  std::string name;
  std::string description;
  std::string scenario;  // resolved; may be empty when every configuration gets one from a level
  world::ScenarioOverrides set;
  std::vector<Factor> factors;
  std::vector<Configuration> configurations;  // in report order
  std::vector<Condition> conditions;
  int repetitions = 10;
  long long first_seed = 1;
  // Seeds after the repetitions' (first_seed + repetitions, ...) that stand in, in order, for a
  // seed of a configuration whose runs are not all usable: a run that did not complete (the thesis
  // reports completed runs), or one failing `keep`. They always run (a static job list, so shards,
  // MPI and resume are unchanged); only the first `repetitions` usable seeds are scored.
  int spare_seeds = 0;
  // keep: {metric, equals_level_of}: a seed is usable only when, in every condition, `metric`
  // equals the number the configuration's level of that factor is named (Table 5.3: first_inside ==
  // k).
  std::string keep_metric;
  std::optional<std::size_t> keep_factor;
  std::vector<GainSpec> gains;
  std::vector<MeanSpec> means;
  std::string thesis_table;   // e.g. "5.1"; empty: no comparison
  std::string thesis_values;  // resolved path of the CSV (table,row,column,value,unit)
  std::vector<CheckSpec> checks;
  std::string fingerprint;  // of the file's text and everything it names (for merge/resume)
};

}  // namespace flotilla::experiment

// Experiment files: what they load to, and every kind of error, located in the file.
#include "engine/experiment/experiment_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "engine/experiment/jobs.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::experiment {
namespace {

using test_support::TempDir;

const std::string kData = test_support::source_dir() + "/tests/experiment/data";

// A valid experiment; `gains` and then `extra` are appended (at line 17 and on).
std::string experiment(const std::string& extra = "", const std::string& gains = "") {
  return "format: flotilla-experiment/1\n"  // 1
         "scenario: " +
         kData +
         "/small_lake.yaml\n"                                                               // 2
         "factors:\n"                                                                       // 3
         "  - name: locations\n"                                                            // 4
         "    levels:\n"                                                                    // 5
         "      - {name: \"3\", set: {mission.locations.random: 3}}\n"                      // 6
         "      - {name: \"4\", set: {mission.locations.random: 4}}\n"                      // 7
         "  - name: alarm_s\n"                                                              // 8
         "    levels:\n"                                                                    // 9
         "      - {name: \"15\", set: {mission.incidents.general_alarm.duration_s: 15}}\n"  // 10
         "conditions:\n"                                                                    // 11
         "  - {name: std, set: {mission.execution: standard, mission.plan: " +
         test_support::source_dir() +
         "/plans/clv_standard.yaml}}\n"                                                    // 12
         "  - {name: int, set: {mission.execution: interrupt}}\n"                          // 13
         "repetitions: 2\n"                                                                // 14
         "gains:\n"                                                                        // 15
         "  - {name: clicks, metric: operator_clicks, standard: std, interrupt: int}\n" +  // 16
         gains +                                                                           // 17
         extra;
}

std::string errors_of(const std::string& text) {
  TempDir dir("flotilla-experiment");
  const std::string path = dir.write("e.yaml", text);
  try {
    const ExperimentSpec e = load_experiment(path);
    check_scenarios(e);
  } catch (const LoadError& err) {
    std::string out = err.what();
    const std::string prefix = dir.path() + "/";
    for (auto p = out.find(prefix); p != std::string::npos; p = out.find(prefix)) {
      out.erase(p, prefix.size());
    }
    return out;
  }
  return "";
}

void expect_error(const std::string& text, const std::string& located) {
  const std::string e = errors_of(text);
  EXPECT_NE(e.find(located), std::string::npos) << "expected: " << located << "\ngot: " << e;
}

TEST(ExperimentLoader, ReadsFactorsConfigurationsConditionsAndGains) {
  TempDir dir("flotilla-experiment");
  const ExperimentSpec e = load_experiment(dir.write("e.yaml", experiment()));
  ASSERT_EQ(e.factors.size(), 2U);
  ASSERT_EQ(e.configurations.size(), 2U);
  EXPECT_EQ(e.configurations[0].id, "3-15");
  EXPECT_EQ(e.configurations[1].id, "4-15");
  ASSERT_EQ(e.conditions.size(), 2U);
  EXPECT_EQ(e.repetitions, 2);
  ASSERT_EQ(e.gains.size(), 1U);
  EXPECT_EQ(e.gains[0].standard_index, 0U);
  EXPECT_EQ(e.gains[0].interrupt_index, 1U);
  EXPECT_EQ(e.name, "e");
  EXPECT_EQ(e.fingerprint.size(), 16U);
  EXPECT_EQ(load_experiment(dir.file("e.yaml"), 5).repetitions, 5);  // --reps
  EXPECT_NE(load_experiment(dir.file("e.yaml"), 5).fingerprint, e.fingerprint);
  EXPECT_NO_THROW(check_scenarios(e));
}

TEST(ExperimentLoader, JobsArePairedAcrossConditions) {
  TempDir dir("flotilla-experiment");
  const ExperimentSpec e = load_experiment(dir.write("e.yaml", experiment()));
  const auto jobs = all_jobs(e);
  ASSERT_EQ(jobs.size(), 8U);
  EXPECT_EQ(jobs[0].id, "3-15/std/1");
  EXPECT_EQ(jobs[1].id, "3-15/std/2");
  EXPECT_EQ(jobs[2].id, "3-15/int/1");
  EXPECT_EQ(jobs[7].id, "4-15/int/2");
  // The condition's overrides come last, above the levels' and the experiment's.
  const JobScenario s = job_scenario(e, jobs[2]);
  EXPECT_EQ(*s.overrides.seed, 1U);
  EXPECT_EQ(s.overrides.set.describe(),
            "mission.locations.random=3; mission.incidents.general_alarm.duration_s=15; "
            "mission.execution=interrupt");
}

TEST(ExperimentLoader, UnknownKeysAndFormat) {
  expect_error(experiment("repetition: 3\n"),
               "e.yaml:17:1: error: unknown key 'repetition' in experiment");
  std::string bad = experiment();
  bad.replace(0, 29, "format: flotilla-experiment/9");
  expect_error(bad, "e.yaml:1:9: error: unsupported format 'flotilla-experiment/9'");
  expect_error(experiment("thesis: {table: \"5.1\", value: x.csv}\n"),
               "e.yaml:17:24: error: unknown key 'value' in thesis");
}

TEST(ExperimentLoader, CrossReferencesAreChecked) {
  expect_error(experiment("",
                          "  - {name: time, metric: completion_time_s, standard: stf, "
                          "interrupt: int}\n"),
               "e.yaml:17:55: error: unknown condition 'stf' in gain 'time' standard");
  expect_error(experiment("",
                          "  - {name: t, metric: completion_time, standard: std, "
                          "interrupt: int}\n"),
               "e.yaml:17:23: error: unknown metric 'completion_time'");
  expect_error(experiment("",
                          "  - {name: clicks, metric: alarms, standard: std, "
                          "interrupt: int}\n"),
               "e.yaml:17:12: error: duplicate gain or mean name 'clicks'");
  expect_error(experiment("configurations: [3-15, 5-15]\n"),
               "e.yaml:17:24: error: unknown configuration '5-15'");
  expect_error(experiment("checks:\n  - {kind: rises_with, quantity: clicks, factor: boats}\n"),
               "e.yaml:18:50: error: unknown factor 'boats' in check.factor");
  expect_error(experiment("checks:\n  - {kind: greater, quantity: clicks, than: time}\n"),
               "e.yaml:18:45: error: unknown gain or mean 'time' in check.than");
  expect_error(experiment("checks:\n  - {kind: bigger, quantity: clicks}\n"),
               "e.yaml:18:12: error: check.kind: unknown check kind 'bigger'");
}

TEST(ExperimentLoader, LevelsAndNames) {
  std::string dup = experiment();
  dup.replace(dup.find("{name: \"4\""), 10, "{name: \"3\"");
  expect_error(dup, "e.yaml:7:16: error: duplicate level name '3'");
  std::string dash = experiment();
  dash.replace(dash.find("{name: \"15\""), 11, "{name: \"1-5\"");
  expect_error(dash, "e.yaml:10:16: error: level name '1-5' contains '-'");
  std::string missing = experiment();
  missing.replace(missing.find(kData + "/small_lake.yaml"), kData.size() + 16, "nowhere.yaml");
  expect_error(missing, "e.yaml:2:11: error: cannot read scenario 'nowhere.yaml'");
}

TEST(ExperimentLoader, OverridesAreCheckedWhereTheyAreWritten) {
  // A typo in a condition's override: located in the experiment file, at the key.
  std::string typo = experiment();
  typo.replace(typo.find("{mission.execution: interrupt}"), 30, "{mission.exection: interrupt}");
  expect_error(typo, "e.yaml:13:31: error: unknown key 'exection'");
  // A bad value in a level's override: at the value.
  std::string value = experiment();
  value.replace(value.find("random: 4}"), 10, "random: -4}");
  expect_error(value,
               "e.yaml:7:53: error: mission.locations.random must be between 1 and 10000, got -4");
  std::string set = experiment("set: [1, 2]\n");
  expect_error(set, "e.yaml:17:6: error: set must be a mapping of key.path: value");
}

TEST(ShippedExperiments, EveryOneLoadsWithEveryScenarioItRuns) {
  // experiments/*.yaml: the thesis' tables and their variants. Each loads strictly, and the
  // scenario of every configuration x condition loads with its overrides (check_scenarios), so a
  // renamed key or a moved scenario is caught here, not at the start of a long sweep.
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(test_support::source_dir() + "/experiments")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 5U) << "table5_1 .. table5_4 and table5_3_passage";
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const ExperimentSpec e = load_experiment(f.string());
    EXPECT_NO_THROW(check_scenarios(e));
    EXPECT_FALSE(all_jobs(e).empty());
  }
}

}  // namespace
}  // namespace flotilla::experiment

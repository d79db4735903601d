// Re-drawing seeds (`spare_seeds`, `keep`): which seeds are scored, which are re-drawn and why, and
// the loader's errors for `keep`. Synthetic runs.csv rows: no simulation.
#include <gtest/gtest.h>

#include <string>

#include "engine/core/file_io.h"
#include "engine/experiment/analysis.h"
#include "engine/experiment/experiment_loader.h"
#include "engine/experiment/jobs.h"
#include "engine/experiment/report.h"
#include "engine/experiment/run_record.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::experiment {
namespace {

using test_support::TempDir;

const std::string kData = test_support::source_dir() + "/tests/experiment/data";

// One factor `inside` (levels 2 and 3), two conditions, 3 repetitions; `extra` from line 14 on.
std::string experiment(const std::string& extra) {
  std::string text = "format: flotilla-experiment/1\n";  // 1
  text += "scenario: ";                                  // 2
  text += kData;
  text += "/small_lake.yaml\n";
  text +=
      "factors:\n"                                                                     // 3
      "  - name: inside\n"                                                             // 4
      "    levels:\n"                                                                  // 5
      "      - {name: \"2\"}\n"                                                        // 6
      "      - {name: \"3\"}\n"                                                        // 7
      "conditions:\n"                                                                  // 8
      "  - {name: std}\n"                                                              // 9
      "  - {name: int}\n"                                                              // 10
      "repetitions: 3\n"                                                               // 11
      "gains:\n"                                                                       // 12
      "  - {name: clicks, metric: operator_clicks, standard: std, interrupt: int}\n";  // 13
  text += extra;
  return text;
}

ExperimentSpec load(TempDir& dir, const std::string& text) {
  return load_experiment(dir.write("e.yaml", text));
}

std::size_t column(const std::string& name) {
  const auto& cols = figure_columns();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (cols[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// A completed run with `clicks` and `first_inside` ("" for none).
RunRow row(const Job& j, const ExperimentSpec& e, double clicks, const std::string& inside) {
  RunRow r{e.configurations[j.configuration].id, e.conditions[j.condition].name, j.seed,
           std::vector<std::string>(figure_columns().size())};
  r.figures[column("exit_status")] = "0";
  r.figures[column("end_reason")] = "plan_completed";
  r.figures[column("plan_completed")] = "true";
  r.figures[column("completion_time_s")] = "100";
  r.figures[column("operator_clicks")] = format_double(clicks);
  r.figures[column("first_inside")] = inside;
  return r;
}

TEST(Redraw, SpareSeedsStandInForRunsThatDidNotComplete) {
  TempDir dir("flotilla-redraw");
  const ExperimentSpec e = load(dir, experiment("spare_seeds: 2\n"));
  const std::vector<Job> jobs = all_jobs(e);
  ASSERT_EQ(jobs.size(), 2U * 2U * 5U);  // 3 repetitions + 2 spare seeds
  RunsByJob runs;
  for (const Job& j : jobs) {
    runs[j.index] = row(j, e, j.condition == 0 ? 30.0 + static_cast<double>(j.seed) : 10.0, "");
  }
  // Configuration 2, seed 2: the interrupt run was stranded; seed 4 stands in for it.
  for (const Job& j : jobs) {
    if (j.configuration == 0 && j.condition == 1 && j.seed == 2) {
      runs[j.index].figures[column("plan_completed")] = "false";
      runs[j.index].figures[column("end_reason")] = "stranded: bravo";
    }
  }
  const Analysis a = analyze(e, jobs, runs);
  ASSERT_EQ(a.configs.size(), 2U);
  EXPECT_EQ(a.configs[0].seeds, (std::vector<long long>{1, 3, 4}));
  ASSERT_EQ(a.configs[0].redrawn.size(), 1U);
  EXPECT_EQ(a.configs[0].redrawn.front(), "2: int stranded: bravo");
  EXPECT_EQ(a.configs[0].gain("clicks")->pairs, 3U);
  // Scored: std clicks 31, 33, 34 against 10.
  EXPECT_DOUBLE_EQ(a.configs[0].gain("clicks")->mean_standard, (31.0 + 33.0 + 34.0) / 3.0);
  EXPECT_EQ(a.configs[1].seeds, (std::vector<long long>{1, 2, 3}));
  EXPECT_TRUE(a.configs[1].redrawn.empty());

  const std::string md_dir = dir.path();
  write_report(md_dir, e, jobs, runs, a);
  const std::string md = read_file(dir.file("report.md")).value_or("");
  EXPECT_NE(md.find("2 spare seeds (4..) stand in for unusable ones: 1 re-drawn"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 2 | 1 3 4 | 1 (2: int stranded: bravo) |"), std::string::npos) << md;
  EXPECT_NE(md.find("**PASS** every configuration has 3 usable seeds"), std::string::npos) << md;
}

TEST(Redraw, KeepScoresOnlySeedsWithTheLevelsCount) {
  TempDir dir("flotilla-redraw");
  const ExperimentSpec e = load(
      dir, experiment("spare_seeds: 1\nkeep: {metric: first_inside, equals_level_of: inside}\n"));
  const std::vector<Job> jobs = all_jobs(e);
  RunsByJob runs;
  for (const Job& j : jobs) {
    // Level 2: seed 1 had no incident; level 3: only seeds 2 and 4 had 3 boats inside.
    std::string inside =
        j.configuration == 0 ? (j.seed == 1 ? "" : "2") : (j.seed == 2 || j.seed == 4 ? "3" : "2");
    runs[j.index] = row(j, e, 20.0, inside);
  }
  const Analysis a = analyze(e, jobs, runs);
  EXPECT_EQ(a.configs[0].seeds, (std::vector<long long>{2, 3, 4}));
  ASSERT_EQ(a.configs[0].redrawn.size(), 1U);
  EXPECT_EQ(a.configs[0].redrawn.front(), "1: std first_inside empty, not 2");
  EXPECT_EQ(a.configs[1].seeds, (std::vector<long long>{2, 4}));
  EXPECT_EQ(a.configs[1].redrawn.size(), 2U);  // 1 and 3; no spare seed left
  EXPECT_EQ(a.configs[1].redrawn.back(), "3: std first_inside 2, not 3");
  write_report(dir.path(), e, jobs, runs, a);
  const std::string md = read_file(dir.file("report.md")).value_or("");
  EXPECT_NE(md.find("**FAIL** every configuration has 3 usable seeds: short: 3 (2)"),
            std::string::npos)
      << md;
}

TEST(Redraw, KeepErrorsAreLocated) {
  auto errors = [](const std::string& extra) {
    TempDir dir("flotilla-redraw");
    try {
      (void)load_experiment(dir.write("e.yaml", experiment(extra)));
    } catch (const LoadError& err) {
      std::string out = err.what();
      const std::string prefix = dir.path() + "/";
      for (auto p = out.find(prefix); p != std::string::npos; p = out.find(prefix)) {
        out.erase(p, prefix.size());
      }
      return out;
    }
    return std::string();
  };
  EXPECT_NE(errors("keep: {metric: first_inside, equals_level_of: insde}\n")
                .find("e.yaml:14:47: error: unknown factor 'insde' in keep.equals_level_of"),
            std::string::npos)
      << errors("keep: {metric: first_inside, equals_level_of: insde}\n");
  EXPECT_NE(errors("keep: {metric: first_insid, equals_level_of: inside}\n")
                .find("e.yaml:14:16: error: unknown metric 'first_insid'"),
            std::string::npos)
      << errors("keep: {metric: first_insid, equals_level_of: inside}\n");
  EXPECT_NE(errors("keep: {metric: first_inside}\n").find("e.yaml:14:7: error:"), std::string::npos)
      << errors("keep: {metric: first_inside}\n");
  EXPECT_NE(errors("spare_seeds: -1\n").find("e.yaml:14:14: error:"), std::string::npos)
      << errors("spare_seeds: -1\n");
}

}  // namespace
}  // namespace flotilla::experiment

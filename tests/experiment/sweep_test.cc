// The sweep in-process: job results independent of the threads, the statistics of a small sweep,
// and the report files.
#include "engine/experiment/sweep.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/core/file_io.h"
#include "engine/experiment/analysis.h"
#include "engine/experiment/experiment_loader.h"
#include "engine/experiment/output_dir.h"
#include "engine/experiment/report.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::experiment {
namespace {

using test_support::TempDir;

const std::string kSmall = test_support::source_dir() + "/tests/experiment/data/small.yaml";

RunsByJob by_job(std::vector<JobResult> results) {
  RunsByJob out;
  for (JobResult& r : results) out[r.index] = std::move(r.row);
  return out;
}

std::string slurp(const std::string& path) {
  return read_file(path).value_or("<missing>");
}

class SmallSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    spec_ = new ExperimentSpec(load_experiment(kSmall));
    SweepOptions one;
    one.threads = 1;
    single_ = new RunsByJob(by_job(run_jobs(*spec_, all_jobs(*spec_), one)));
  }
  static void TearDownTestSuite() {
    delete spec_;
    delete single_;
  }
  static ExperimentSpec* spec_;
  static RunsByJob* single_;
};
ExperimentSpec* SmallSweep::spec_ = nullptr;
RunsByJob* SmallSweep::single_ = nullptr;

TEST_F(SmallSweep, EveryJobHasARow) {
  ASSERT_EQ(single_->size(), 12U);
  const RunRow& first = single_->at(0);
  EXPECT_EQ(first.config, "3");
  EXPECT_EQ(first.condition, "std");
  EXPECT_EQ(first.seed, 1);
  EXPECT_EQ(first.figure("exit_status"), "0");
  EXPECT_FALSE(first.figure("operator_clicks").empty());
  EXPECT_EQ(first.figure("alarms"), "1");
}

TEST_F(SmallSweep, TwoThreadsGiveTheSameRows) {
  SweepOptions two;
  two.threads = 2;
  std::vector<std::size_t> order;
  two.on_done = [&](const JobResult& r) { order.push_back(r.index); };
  const RunsByJob parallel = by_job(run_jobs(*spec_, all_jobs(*spec_), two));
  ASSERT_EQ(order.size(), 12U);
  TempDir a("flotilla-sweep"), b("flotilla-sweep");
  write_runs_csv(a.path(), *single_);
  write_runs_csv(b.path(), parallel);
  EXPECT_EQ(slurp(a.file("runs.csv")), slurp(b.file("runs.csv")));
}

TEST_F(SmallSweep, StatisticsUsePairedCompletedRuns) {
  const auto jobs = all_jobs(*spec_);
  const Analysis a = analyze(*spec_, jobs, *single_);
  ASSERT_EQ(a.configs.size(), 2U);
  EXPECT_EQ(a.jobs, 12U);
  EXPECT_EQ(a.runs, 12U);
  EXPECT_EQ(a.completed + a.not_completed.size(), 12U);
  const GainResult* clicks = a.configs[0].gain("clicks");
  ASSERT_NE(clicks, nullptr);
  // The standard operator re-enters boats and locations after the alarm: more clicks.
  EXPECT_GT(clicks->gain, 0.0);
  EXPECT_GT(clicks->mean_standard, clicks->mean_interrupt);
  EXPECT_LE(clicks->pairs, 3U);
}

TEST_F(SmallSweep, ARunThatDidNotCompleteIsLeftOut) {
  RunsByJob runs = *single_;
  RunRow& r = runs.at(0);  // 3/std/1
  r.figures[2] = "false";  // plan_completed
  r.figures[1] = "duration";
  const Analysis a = analyze(*spec_, all_jobs(*spec_), runs);
  ASSERT_FALSE(a.not_completed.empty());
  EXPECT_EQ(a.not_completed.front(), "3/std/1: duration");
  EXPECT_LT(a.configs[0].gain("clicks")->pairs, 3U);
}

TEST_F(SmallSweep, ReportHasTheTableChecksAndPlots) {
  TempDir dir("flotilla-report");
  const auto jobs = all_jobs(*spec_);
  write_report(dir.path(), *spec_, jobs, *single_, analyze(*spec_, jobs, *single_));
  const std::string md = slurp(dir.file("report.md"));
  EXPECT_NE(md.find("## Table T: thesis / ours / difference"), std::string::npos) << md;
  EXPECT_NE(md.find("| clicks gain thesis | ours | diff |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3 | "), std::string::npos);
  EXPECT_NE(md.find("every gain the thesis prints has our sign and significance"),
            std::string::npos);
  EXPECT_NE(md.find("std_alarms >= int_alarms"), std::string::npos) << md;
  EXPECT_NE(md.find("n.p."), std::string::npos);  // the thesis prints no time gain for row 3
  const std::string csv = slurp(dir.file("table.csv"));
  EXPECT_EQ(csv.rfind("table,row,quantity,value,sem,n,mean_std,mean_int,p_welch,p_paired,", 0), 0U);
  EXPECT_NE(csv.find("T,4,clicks,"), std::string::npos);
  const std::string png = slurp(dir.file("gains.png"));
  EXPECT_EQ(png.substr(0, 4), "\x89PNG");
  EXPECT_NE(slurp(dir.file("completion_times.svg")).find("<svg"), std::string::npos);
}

TEST(Shards, SplitTheJobsRoundRobin) {
  const Shard s = parse_shard("2/3");
  EXPECT_FALSE(s.takes(0));
  EXPECT_TRUE(s.takes(1));
  EXPECT_TRUE(s.takes(4));
  EXPECT_THROW(parse_shard("3/2"), std::invalid_argument);
  EXPECT_THROW(parse_shard("1-2"), std::invalid_argument);
  EXPECT_THROW(parse_shard("0/2"), std::invalid_argument);
  try {
    parse_shard("a/b");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--shard must be K/N with whole numbers, e.g. 2/8, got 'a/b'");
  }
}

TEST(RunRecord, CsvLinesReadBack) {
  RunRow r{"3-20-10", "std", 7, std::vector<std::string>(figure_columns().size())};
  r.figures[1] = "error: a, \"quoted\" thing";
  const auto back = parse_csv_line(csv_line(r));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->figures[1], r.figures[1]);
  EXPECT_EQ(back->seed, 7);
  EXPECT_FALSE(parse_csv_line("a,b"));
  EXPECT_EQ(format_double(612.425), "612.425");
  EXPECT_EQ(format_double(0.1 + 0.2), "0.30000000000000004");
}

}  // namespace
}  // namespace flotilla::experiment

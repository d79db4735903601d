// `flotilla experiment` end to end: the same bytes for --jobs 1 and 2, shards merged, a resume
// after Ctrl-C; `flotilla run --set` errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "engine/core/file_io.h"
#include "tests/support/cli.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla {
namespace {

using test_support::interrupt_flotilla;
using test_support::run_flotilla;
using test_support::TempDir;

const std::string kSmall = test_support::source_dir() + "/tests/experiment/data/small.yaml";

std::string slurp(const std::string& path) {
  return read_file(path).value_or("<missing>");
}

std::size_t lines(const std::string& path) {
  const std::string s = slurp(path);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

void expect_same_results(const std::string& a, const std::string& b) {
  for (const char* f : {"runs.csv", "table.csv", "report.md"}) {
    EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << f << " differs: " << a << " " << b;
  }
}

class ExperimentCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("flotilla-experiment-cli");
    const auto r = run_flotilla("experiment '" + kSmall + "' -q -j 1 -o one", *dir_);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string out(const std::string& name) { return dir_->file(name); }
  static TempDir* dir_;
};
TempDir* ExperimentCli::dir_ = nullptr;

TEST_F(ExperimentCli, WritesEveryOutput) {
  EXPECT_EQ(lines(out("one/runs.csv")), 13U);  // header + 2 x 2 x 3
  EXPECT_EQ(lines(out("one/progress.jsonl")), 12U);
  EXPECT_NE(slurp(out("one/progress.jsonl")).find("\"wall_s\":"), std::string::npos);
  EXPECT_EQ(slurp(out("one/runs.csv")).find("wall"), std::string::npos);
  for (const char* f : {"manifest.json", "report.md", "table.csv", "gains.png", "gains.svg",
                        "completion_times.png", "completion_times.svg"}) {
    EXPECT_TRUE(std::filesystem::exists(out(std::string("one/") + f))) << f;
  }
}

TEST_F(ExperimentCli, TwoJobsGiveTheSameBytes) {
  const auto r = run_flotilla("experiment '" + kSmall + "' -j 2 -o two", *dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ran 12 jobs"), std::string::npos) << r.out;
  expect_same_results(out("one"), out("two"));
}

TEST_F(ExperimentCli, MergedShardsGiveTheSameBytes) {
  for (const char* k : {"1", "2", "3"}) {
    const auto r =
        run_flotilla("experiment '" + kSmall + "' -q --shard " + k + "/3 -o s" + k, *dir_);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(lines(out(std::string("s") + k + "/runs.csv")), 5U);
  }
  const auto partial = run_flotilla("experiment merge s1 s2 -o partial", *dir_);
  EXPECT_EQ(partial.code, 2);
  EXPECT_NE(partial.err.find("4 jobs have no result in these folders"), std::string::npos)
      << partial.err;
  const auto m = run_flotilla("experiment merge s3 s1 s2 -o merged", *dir_);
  ASSERT_EQ(m.code, 0) << m.err;
  expect_same_results(out("one"), out("merged"));
}

TEST_F(ExperimentCli, ResumeAfterCtrlCGivesTheSameBytes) {
  const std::string dir = out("resumed");
  std::filesystem::create_directories(dir);
  const int code = interrupt_flotilla({"experiment", kSmall, "-q", "-j", "1", "-o", dir},
                                      test_support::file_reaches(dir + "/progress.jsonl", 100),
                                      std::chrono::milliseconds(60000));
  EXPECT_EQ(code, 130);
  const std::size_t before = lines(dir + "/progress.jsonl");
  EXPECT_GE(before, 1U);
  EXPECT_LT(before, 12U) << "the sweep ended before Ctrl-C: nothing was resumed";
  const auto r = run_flotilla("experiment '" + kSmall + "' --resume -o resumed", *dir_);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("from before (--resume)"), std::string::npos) << r.out;
  EXPECT_EQ(lines(dir + "/progress.jsonl"), 12U);
  expect_same_results(out("one"), dir);
}

TEST_F(ExperimentCli, ResumeRefusesAnotherExperiment) {
  const auto r = run_flotilla("experiment '" + kSmall + "' --reps 2 --resume -o one", *dir_);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("holds results of another experiment"), std::string::npos) << r.err;
}

TEST_F(ExperimentCli, BadArgumentsAreOneLine) {
  const auto shard = run_flotilla("experiment '" + kSmall + "' --shard 4/3", *dir_);
  EXPECT_EQ(shard.code, 2);
  EXPECT_EQ(shard.err, "flotilla: error: --shard K/N needs 1 <= K <= N, got '4/3'\n");
  const auto none = run_flotilla("experiment", *dir_);
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("give an experiment FILE"), std::string::npos);
}

TEST_F(ExperimentCli, BadExperimentFileIsLocated) {
  dir_->write("bad.yaml", "format: flotilla-experiment/1\nfactor: []\n");
  const auto r = run_flotilla("experiment bad.yaml", *dir_);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.yaml:2:1: error: unknown key 'factor' in experiment"),
            std::string::npos)
      << r.err;
}

TEST(RunSet, OverridesAreAppliedAndErrorsLocated) {
  TempDir dir("flotilla-run-set");
  const std::string scenario =
      test_support::source_dir() + "/tests/experiment/data/small_lake.yaml";
  const auto bad = run_flotilla(
      "run '" + scenario + "' -q --set sim.duration_s=5 --set mission.exection=standard", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--set:2:9: error: unknown key 'exection'"), std::string::npos) << bad.err;
  const auto ok =
      run_flotilla("run '" + scenario + "' -q --set sim.duration_s=5 --summary s.json", dir);
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(slurp(dir.file("s.json")).find("\"sim_time_s\": 5"), std::string::npos);
}

}  // namespace
}  // namespace flotilla

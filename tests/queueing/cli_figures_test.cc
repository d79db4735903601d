// `flotilla experiment balking --figure / --all / --q-tables`: every figure's files, CSVs
// byte-identical for any --jobs, the report's sections, and the errors of bad figure ids, of
// conflicting modes and of Q-table files of another schema.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/cli.h"
#include "tests/support/temp_dir.h"

namespace flotilla {
namespace {

using test_support::run_flotilla;
using test_support::TempDir;
using ::testing::HasSubstr;

std::string read(const std::string& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

TEST(ExperimentBalkingFigures, AllWritesEveryFigureAndBothTables) {
  TempDir dir("flotilla-figures");
  const auto r = run_flotilla(
      "experiment balking --all --runs 3 --seeds 2 --episodes 300 --block 50 -o all -j 2", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  for (int n = 1; n <= 16; ++n) {
    const std::string stem = dir.file("all/fig6_" + std::to_string(n));
    for (const char* ext : {".csv", ".png", ".svg"}) {
      EXPECT_TRUE(std::filesystem::exists(stem + ext)) << stem << ext;
    }
    if (n >= 6) {
      EXPECT_TRUE(std::filesystem::exists(stem + "_runs.csv")) << stem;
    }
  }
  for (const char* beyond : {"all/fig7_2a.csv", "all/fig7_2b.png", "all/fig7_2b_runs.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.file(beyond))) << beyond;
  }
  EXPECT_TRUE(std::filesystem::exists(dir.file("all/table6_2/table6_2.csv")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("all/table6_3/report.md")));
  const std::string md = read(dir.file("all/report.md"));
  EXPECT_THAT(md, HasSubstr("## Fig. 6.8: idle time, baselines and trained models"));
  EXPECT_THAT(md, HasSubstr("idle-time reduction of LocalState-OQ against FIFO"));
  EXPECT_THAT(md, HasSubstr("## Table 6.2 on the abstract team model"));
  // 300 episodes cannot show the switch at 2150: the report says so instead of comparing.
  EXPECT_THAT(md, HasSubstr("The switch at episode 2150 needs 100 episodes on either side"));
  EXPECT_THAT(read(dir.file("all/fig6_2.csv")),
              HasSubstr("series,first_episode,episodes,seeds,mean_reward,sem_reward\n"
                        "FullState,0,50,2,"));
  EXPECT_THAT(read(dir.file("all/fig6_8.csv")),
              HasSubstr("bar,runs,idle_s_mean,idle_s_sem\nFIFO,3,"));
}

TEST(ExperimentBalkingFigures, CsvIsByteIdenticalForAnyJobs) {
  TempDir dir("flotilla-figures");
  const std::string common =
      "experiment balking --figure 6.3,6.8,6.13 --runs 4 --seeds 3 --episodes 2300 ";
  const auto a = run_flotilla(common + "-o one -j 1", dir);
  ASSERT_EQ(a.code, 0) << a.err;
  const auto b = run_flotilla(common + "-o two -j 2", dir);
  ASSERT_EQ(b.code, 0) << b.err;
  for (const char* f :
       {"fig6_3.csv", "fig6_8.csv", "fig6_8_runs.csv", "fig6_13_runs.csv", "report.md"}) {
    EXPECT_EQ(read(dir.file(std::string("one/") + f)), read(dir.file(std::string("two/") + f)))
        << f;
  }
  EXPECT_THAT(read(dir.file("one/report.md")), HasSubstr("100 before switch"));
  EXPECT_FALSE(std::filesystem::exists(dir.file("one/fig6_1.csv")));
}

TEST(ExperimentBalkingFigures, LoadsLearnedTablesAndRefusesAnotherSchema) {
  TempDir dir("flotilla-figures");
  ASSERT_EQ(run_flotilla("learn balking --method oq --episodes 200 --seeds 2 -o q", dir).code, 0);
  const auto ok =
      run_flotilla("experiment balking --figure 6.9 --q-tables q --seeds 2 --runs 3 -o fig", dir);
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_THAT(read(dir.file("fig/report.md")), HasSubstr("learners loaded from q"));
  // Trained here on the same seeds and episodes: the same test runs as from the files.
  const auto here = run_flotilla(
      "experiment balking --figure 6.9 --seeds 2 --episodes 200 --runs 3 -o here", dir);
  ASSERT_EQ(here.code, 0) << here.err;
  EXPECT_EQ(read(dir.file("fig/fig6_9_runs.csv")), read(dir.file("here/fig6_9_runs.csv")));

  ASSERT_EQ(run_flotilla("learn balking --method uq --episodes 50 --seeds 2 -o u", dir).code, 0);
  std::filesystem::copy_file(dir.file("u/q_uq_seed0.json"), dir.file("q/q_oq_seed0.json"),
                             std::filesystem::copy_options::overwrite_existing);
  const auto bad =
      run_flotilla("experiment balking --figure 6.9 --q-tables q --seeds 2 --runs 3 -o bad", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("q/q_oq_seed0.json: error: the Q-table's observation schema "
                                 "balking/uq"));
  EXPECT_THAT(bad.err, HasSubstr("--q-tables q: the Q-tables cannot be used"));
}

TEST(ExperimentBalkingFigures, RefusesBadFiguresAndConflictingModes) {
  TempDir dir("flotilla-figures");
  auto r = run_flotilla("experiment balking --figure 6.17 -o x", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--figure '6.17' is not 6.1 ... 6.16"));
  r = run_flotilla("experiment balking --table 6.2 --figure 6.1 -o x", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("give one of --table 6.2|6.3, --figure 6.1...6.16, --all"));
  r = run_flotilla("experiment balking -o x", dir);
  EXPECT_EQ(r.code, 2);
  r = run_flotilla("experiment balking --figure 6.6 --q-tables nowhere -o x", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--q-tables 'nowhere' is not a folder"));
}

TEST(QueueCliBnExpression, SimulatesTheExpressionBesideItsClosedForm) {
  TempDir dir("flotilla-figures");
  const auto r = run_flotilla(
      "queue simulate --arrival-rate 0.25 --service-rate 0.27 --balking 'bn:1/(n+1)' "
      "--events 200000 --json",
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("M/M/1 with balking b_n"));
  const auto bad = run_flotilla(
      "queue simulate --arrival-rate 0.25 --service-rate 0.27 --balking 'bn:1/(n+' --json", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err,
              HasSubstr("--balking bn:1/(n+: at column 6: expected a number, n, a function"));
}

TEST(ExperimentBalkingFigures, TablesTakeNoiseOnTheRates) {
  TempDir dir("flotilla-figures");
  ASSERT_EQ(run_flotilla("experiment balking --table 6.2 --runs 5 -o plain", dir).code, 0);
  const auto r =
      run_flotilla("experiment balking --table 6.2 --runs 5 --noise-mu 0.4 -o noisy", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(read(dir.file("plain/runs.csv")), read(dir.file("noisy/runs.csv")));
  EXPECT_THAT(read(dir.file("noisy/report.md")),
              HasSubstr("scaled by U(1 - x, 1 + x) with x = 0 and 0.4"));
  const auto bad = run_flotilla("experiment balking --table 6.2 --noise-mu 1.5 -o x", dir);
  EXPECT_NE(bad.code, 0);
}

}  // namespace
}  // namespace flotilla

// The balking commands end to end: queue simulate's JSON against its closed form, queue check,
// learn balking's outputs and their independence of --jobs, experiment balking's tables, and the
// errors of bad options and configs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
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

TEST(QueueCli, SimulateJsonCarriesTheClosedForm) {
  TempDir dir("flotilla-queue");
  const auto r = run_flotilla(
      "queue simulate --arrival-rate 0.25 --service-rate 0.27 --capacity 5 --events 2000000 "
      "--seed 3 --json",
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["closed_form"]["model"], "M/M/1/K");
  const double exact = j["closed_form"]["lost_fraction"].get<double>();
  EXPECT_NEAR(exact, 0.136315, 1e-6);
  EXPECT_NEAR(j["lost_fraction"].get<double>() / exact, 1.0, 0.02);
}

TEST(QueueCli, SimulateRefusesBadOptions) {
  TempDir dir("flotilla-queue");
  auto r = run_flotilla("queue simulate --arrival-rate 0.3 --service-rate 0.27", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("rho = lambda / mu >= 1 without a capacity or balking"));
  r = run_flotilla("queue simulate --arrival-rate 0.2 --service-rate 0.27 --balking naor:1", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "flotilla: error: queue simulate: --balking naor:R,C needs a reward R > 0 and a cost "
            "C > 0 per second\n");
  r = run_flotilla("queue simulate --arrival-rate 0.2 --service-rate 0.27 --discipline lifo", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown --discipline 'lifo' (fifo or sjf)"));
}

TEST(QueueCli, CheckPassesEveryOracle) {
  TempDir dir("flotilla-queue");
  const auto r = run_flotilla("queue check --scale 0.2", dir);
  // At a fifth of the length the 1 % checks still hold (the test of full length is
  // QueueOracles in queueing_tests); the command's exit code says whether all held.
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("0 off by 1 % or more"));
  EXPECT_THAT(r.out, HasSubstr("transient.sojourn"));
}

TEST(LearnCli, OutputsAreTheSameForAnyJobs) {
  TempDir dir("flotilla-learn");
  const auto a =
      run_flotilla("learn balking --method oq --episodes 200 --seeds 3 -o one -j 1", dir);
  ASSERT_EQ(a.code, 0) << a.err;
  const auto b =
      run_flotilla("learn balking --method oq --episodes 200 --seeds 3 -o two -j 2", dir);
  ASSERT_EQ(b.code, 0) << b.err;
  for (const char* f : {"curve.csv", "curve_mean.csv", "q_oq_seed0.json", "q_oq_seed2.json"}) {
    EXPECT_EQ(read(dir.file(std::string("one/") + f)), read(dir.file(std::string("two/") + f)))
        << f;
  }
  EXPECT_THAT(read(dir.file("one/curve.csv")), HasSubstr("episode,seed,reward,balk_pct"));
  std::ifstream png(dir.file("one/curve.png"));
  EXPECT_TRUE(png.good());
}

TEST(LearnCli, BadConfigIsLocated) {
  TempDir dir("flotilla-learn");
  dir.write("bad.yaml", "balking:\n  learning: {gamma: 1.5}\n");
  const auto r = run_flotilla("learn balking --method uq --config bad.yaml -o out", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:2:21: error: balking.learning.gamma must be in [0, 1], "
                               "got 1.5"));
  const auto m = run_flotilla("learn balking --method xq -o out", dir);
  EXPECT_EQ(m.code, 2);
  EXPECT_THAT(m.err, HasSubstr("unknown --method 'xq'"));
}

TEST(ExperimentBalkingCli, Table62ReportsOursBesideTheThesis) {
  TempDir dir("flotilla-balking");
  const auto r = run_flotilla("experiment balking --table 6.2 -o t62", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = read(dir.file("t62/report.md"));
  EXPECT_THAT(md, HasSubstr("| Dynamic Thresh. | 30 |"));
  EXPECT_THAT(md, HasSubstr("holds: total waiting time DT < SJF < FIFO"));
  EXPECT_THAT(read(dir.file("t62/table6_2.csv")), HasSubstr("thesis_total_wait_s"));
  const auto j2 = run_flotilla("experiment balking --table 6.2 -o t62b -j 2", dir);
  ASSERT_EQ(j2.code, 0);
  EXPECT_EQ(read(dir.file("t62/runs.csv")), read(dir.file("t62b/runs.csv")));
  const auto bad = run_flotilla("experiment balking --table 6.9 -o x", dir);
  EXPECT_EQ(bad.code, 2);
}

}  // namespace
}  // namespace flotilla

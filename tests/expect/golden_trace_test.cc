// Golden-trace regression: a test records its own golden in a temporary folder, passes against
// it, and a changed run or a changed golden is reported at the first tick and field that differ.
#include "engine/expect/golden_trace.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/file_io.h"
#include "engine/expect/plan_test.h"
#include "tests/expect/expect_test_util.h"
#include "tests/support/source_paths.h"

namespace flotilla::expect {
namespace {

using test_support::TempDir;
using testing::write_scenario;

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

void write_lines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream out(path, std::ios::trunc);
  for (const std::string& l : lines) out << l << "\n";
}

std::string only_failure(const CaseResult& r) {
  if (r.seeds.size() != 1 || r.seeds[0].failures.size() != 1) return r.report();
  return r.seeds[0].failures[0].message;
}

class GoldenTest : public ::testing::Test {
 protected:
  GoldenTest() : dir_("flotilla-expect-golden") {
    // crash.yaml: 90 s at 1/40 s, sampled every second (40 ticks).
    path_ = write_scenario(dir_, "crash_golden.yaml", "crash.yaml", "  golden: run.golden\n");
    TestOptions record;
    record.update_golden = true;
    const CaseResult r = run_scenario_test(path_, record);
    EXPECT_TRUE(r.passed) << r.report();
    EXPECT_EQ(r.seeds.at(0).golden_written, dir_.file("run.golden"));
  }
  TempDir dir_;
  std::string path_;
};

TEST_F(GoldenTest, TheSameRunMatches) {
  const CaseResult again = run_scenario_test(path_);
  EXPECT_TRUE(again.passed) << again.report();
  const std::vector<std::string> golden = lines_of(dir_.file("run.golden"));
  ASSERT_EQ(golden.size(), 2u + 90u);  // the header, t = 0, 1, ..., 90 s
  EXPECT_NE(golden[0].find("\"format\":\"flotilla-golden/1\""), std::string::npos);
}

TEST_F(GoldenTest, AChangedFieldIsReportedAtItsTick) {
  std::vector<std::string> golden = lines_of(dir_.file("run.golden"));
  nlohmann::ordered_json sample = nlohmann::ordered_json::parse(golden[1 + 3]);  // t = 3 s
  sample["fields"]["bravo.yaw"] = sample["fields"]["bravo.yaw"].get<double>() + 0.5;
  golden[1 + 3] = sample.dump();
  write_lines(dir_.file("run.golden"), golden);
  const CaseResult r = run_scenario_test(path_);
  EXPECT_FALSE(r.passed);
  const std::string msg = only_failure(r);
  const std::string want = "golden " + dir_.file("run.golden") +
                           ": first difference at tick 120 (t=3.00 s): bravo.yaw is ";
  EXPECT_EQ(msg.substr(0, want.size()), want) << msg;
  EXPECT_NE(msg.find("difference -0.5)"), std::string::npos) << msg;
}

TEST_F(GoldenTest, AChangedRunIsReportedAtTheFirstDifferingSample) {
  // The same scenario with charlie starting half a metre further east.
  const std::string model = test_support::source_path("models/airboat/airboat.urdf");
  std::string boats = "boats:\n";
  boats += "  - {name: alpha, model: " + model + ", position: [60, 50], yaw_deg: 0}\n";
  boats += "  - {name: bravo, model: " + model + ", position: [180, 50], yaw_deg: 180}\n";
  boats += "  - {name: charlie, model: " + model + ", position: [100.5, 100], yaw_deg: 0}\n";
  const std::string changed =
      write_scenario(dir_, "crash_changed.yaml", "crash.yaml", "  golden: run.golden\n", boats);
  const CaseResult r = run_scenario_test(changed);
  const std::string msg = only_failure(r);
  EXPECT_NE(msg.find("first difference at tick 0 (t=0.00 s): charlie.x is 100.5 (golden 100"),
            std::string::npos)
      << msg;
}

TEST_F(GoldenTest, ChangedEventsAndAShorterRunAreNamed) {
  const std::vector<std::string> recorded = lines_of(dir_.file("run.golden"));
  std::vector<std::string> golden = recorded;
  nlohmann::ordered_json sample = nlohmann::ordered_json::parse(golden[1 + 2]);
  sample["events"].push_back("alpha WaypointReached");
  golden[1 + 2] = sample.dump();
  write_lines(dir_.file("run.golden"), golden);
  const std::string msg = only_failure(run_scenario_test(path_));
  EXPECT_NE(msg.find("first difference at tick 80 (t=2.00 s): event "), std::string::npos) << msg;
  EXPECT_NE(msg.find(" since the last sample is nothing (golden 'alpha WaypointReached')"),
            std::string::npos)
      << msg;

  golden = recorded;
  golden.resize(1 + 50);  // through t = 49 s
  write_lines(dir_.file("run.golden"), golden);
  TestOptions compare;
  const std::string shorter = only_failure(run_scenario_test(path_, compare));
  EXPECT_NE(shorter.find("the golden ends at tick 1960; the run goes on to tick 3600 (t=90.00 s)"),
            std::string::npos)
      << shorter;
}

TEST(Golden, AMissingOrMalformedGoldenFailsTheCase) {
  TempDir dir("flotilla-expect-golden");
  const std::string path =
      write_scenario(dir, "g.yaml", "crash.yaml", "  golden: {file: none.golden, every_s: 10}\n");
  const CaseResult r = run_scenario_test(path);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(only_failure(r), "golden: cannot read golden file '" + dir.file("none.golden") +
                                 "'; record it with flotilla test --update-golden");
  dir.write("none.golden", "{\"format\":\"something else\"}\n");
  EXPECT_EQ(only_failure(run_scenario_test(path)), "golden: " + dir.file("none.golden") +
                                                       ":1: not a golden file (format " +
                                                       "flotilla-golden/1)");
}

TEST(Golden, OneFilePerSeedForSeveralSeeds) {
  EXPECT_EQ(golden_path_for_seed("a/run.golden", 7, false), "a/run.golden");
  EXPECT_EQ(golden_path_for_seed("a/run.golden", 7, true), "a/run.seed7.golden");
}

}  // namespace
}  // namespace flotilla::expect

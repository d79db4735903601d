// Every expectation kind passing on a run where it holds and failing, with its message (what,
// which boat, when, the value seen), on one where it does not; over seeds, the rate.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "engine/core/diagnostics.h"
#include "engine/expect/plan_test.h"
#include "tests/expect/expect_test_util.h"

namespace flotilla::expect {
namespace {

using test_support::TempDir;
using testing::write_scenario;

TempDir& temp() {
  static TempDir dir("flotilla-expect-checks");
  return dir;
}

CaseResult run_case(const std::string& base, const std::string& expect_lines,
                    const std::string& extra = "") {
  static int n = 0;
  const std::string path =
      write_scenario(temp(), "case" + std::to_string(++n) + ".yaml", base, expect_lines, extra);
  return run_scenario_test(path);
}

// The messages of a one-seed case, in order.
std::vector<std::string> messages(const CaseResult& r) {
  std::vector<std::string> out;
  if (!r.error.empty()) out.push_back("ERROR: " + r.error);
  for (const SeedResult& s : r.seeds) {
    for (const Failure& f : s.failures) out.push_back(f.message);
  }
  return out;
}

// The one message matching `pattern` (a regex over the whole message); "" when none or several.
std::string matching(const std::vector<std::string>& all, const std::string& pattern) {
  const std::regex re(pattern);
  std::string found;
  int n = 0;
  for (const std::string& m : all) {
    if (std::regex_match(m, re)) {
      found = m;
      ++n;
    }
  }
  return n == 1 ? found : "";
}

std::string all_text(const std::vector<std::string>& all) {
  std::string s;
  for (const std::string& m : all) s += m + "\n";
  return s;
}

const std::string kT = R"(\d+\.\d\d)";  // a time in a message
const std::string kD = R"(\d+\.\d+)";   // a distance (more decimals near its limit)

// --- Safety and scripted progress on scripted runs (crash.yaml, hold.yaml).

TEST(SafetyChecks, PassWhereTheyHold) {
  const CaseResult r =
      run_case("hold.yaml",
               "  no_collisions: [boat, shore]\n  min_separation_m: 20\n"
               "  stay_inside: [west_half, {area: dock_box, boats: [alpha]}]\n"
               "  never_inside: [{area: dock_box, boats: [bravo]}]\n  battery_above: 0.5\n"
               "  end_reason: duration\n");
  EXPECT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.checks, 8);
}

TEST(SafetyChecks, FailWithWhatWhoWhenAndTheValue) {
  const CaseResult r = run_case("crash.yaml",
                                "  no_collisions: [boat, shore]\n  min_separation_m: 3\n"
                                "  end_reason: idle\n");
  EXPECT_FALSE(r.passed);
  const auto all = messages(r);
  EXPECT_NE(matching(all,
                     "no_collisions: (alpha collided with boat bravo|bravo collided with "
                     "boat alpha) at t=" +
                         kT + " s"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all, "no_collisions: charlie ran into island:heron_island at t=" + kT + " s"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all, "min_separation_m: alpha and bravo were " + kD + " m apart at t=" + kT +
                              " s \\(needs at least 3 m\\)"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all,
                     "end_reason: the run ended with duration at t=90.00 s \\(expected "
                     "idle\\)"),
            "")
      << all_text(all);
  // The failure names the boats and the time.
  for (const Failure& f : r.seeds.at(0).failures) {
    if (f.check == "min_separation_m") {
      EXPECT_EQ(f.boat, "alpha, bravo");
      ASSERT_TRUE(f.time_s.has_value());
      EXPECT_GT(*f.time_s, 0.0);
      EXPECT_LT(*f.time_s, 90.0);
    }
  }
}

TEST(AreaAndBatteryChecks, FailWithTheBoatAndWhere) {
  const CaseResult r = run_case("hold.yaml",
                                "  stay_inside: dock_box\n  never_inside: {area: west_half, boats: "
                                "[alpha]}\n  battery_above: 0.9999\n");
  const auto all = messages(r);
  EXPECT_NE(matching(all, "stay_inside dock_box: bravo left the area at t=" + kT +
                              " s, at \\(-?[0-9.]+, -?[0-9.]+\\)"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all, "never_inside west_half: alpha entered the area at t=" + kT +
                              " s, at \\(-?[0-9.]+, -?[0-9.]+\\)"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all, "battery_above: bravo's battery was at 0\\.\\d+ of its capacity at t=" +
                              kT + " s \\(needs above 0.9999\\)"),
            "")
      << all_text(all);
}

TEST(ReachAndStationChecks, PassWhereTheyHold) {
  const CaseResult r =
      run_case("hold.yaml",
               "  reaches: {boat: bravo, point: [100, 150], within_s: 120, radius_m: 5}\n"
               "  station_within_m:\n"
               "    - {boat: alpha, radius_m: 20, during: [30, 200]}\n"
               "    - {boat: bravo, radius_m: 20, during: [150, 200], point: [100, 150]}\n");
  EXPECT_TRUE(r.passed) << r.report();
}

TEST(ReachAndStationChecks, FailWithTheDistanceSeen) {
  const CaseResult r =
      run_case("hold.yaml",
               "  reaches: {boat: bravo, point: dock, within_s: 50}\n"
               "  station_within_m:\n"
               "    - {boat: alpha, radius_m: 0.01, during: [30, 200]}\n"
               "    - {boat: bravo, radius_m: 8, during: [0, 100]}\n"
               "    - {boat: bravo, radius_m: 8, during: [180, 500], point: [100, 150]}\n");
  // (The last window starts once bravo is back: from 11 m off at 120 s its station keeping
  // first coasts 15 s to learn the drift, docs/physics.md, and is within 8 m at about 175 s.)
  const auto all = messages(r);
  EXPECT_NE(matching(all, "reaches: bravo did not come within 3 m of dock by t=50 s \\(closest: " +
                              kD + " m at t=" + kT + " s\\)"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all, "station_within_m: alpha was " + kD +
                              " m from its station point \\(60, 60\\) at t=" + kT +
                              " s \\(allowed 0.01 m\\)"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all, "station_within_m: bravo was not holding station at t=" + kT +
                              " s \\(its controller was in mode goto\\)"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all,
                     "station_within_m: the run ended at t=200.00 s, before the window "
                     "\\[180, 500\\] s ended"),
            "")
      << all_text(all);
}

// --- Outcome, progress and plan checks on a mission (pond.yaml: alpha alone, four locations).

const std::string kPondPasses =
    "  plan_completed: true\n  completed_within_s: 390\n  end_reason: plan_completed\n"
    "  visits: {alpha: [L1, L7, L12, L16]}\n  all_locations_visited: true\n"
    "  reaches: {boat: alpha, point: L16, within_s: 390}\n"
    "  marking_at_end: {end: 1, clv_interrupts/execute: 0}\n"
    "  fires: [allocated, clv_interrupts/all_paths_done]\n"
    "  never_fires: [alarm, start_proxy_interrupt]\n  clicks_at_most: 100\n";

TEST(MissionChecks, PassWhereTheyHold) {
  const CaseResult r = run_case("pond.yaml", kPondPasses);
  EXPECT_TRUE(r.passed) << r.report();
  EXPECT_EQ(r.checks, 13);
}

TEST(MissionChecks, FailOnACompletedRun) {
  const CaseResult r =
      run_case("pond.yaml",
               "  plan_completed: false\n  completed_within_s: 1\n  end_reason: duration\n"
               "  visits: {alpha: [L1, L23]}\n  marking_at_end: {end: 7}\n"
               "  fires: start_general_interrupt\n  never_fires: allocated\n  clicks_at_most: 0\n");
  const auto all = messages(r);
  EXPECT_NE(matching(all, "plan_completed: the plan completed at t=" + kT +
                              " s \\(expected it not to\\)"),
            "")
      << all_text(all);
  EXPECT_NE(
      matching(all, "completed_within_s: the plan completed at t=" + kT + " s, later than 1 s"), "")
      << all_text(all);
  EXPECT_NE(matching(all, "end_reason: the run ended with plan_completed at t=" + kT +
                              " s \\(expected duration\\)"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all, "visits: alpha did not visit L23 \\(it visited: L1, L12, L16, L7\\)"), "")
      << all_text(all);
  EXPECT_NE(matching(all,
                     "marking_at_end: end held 1 token\\(s\\) at the end \\(expected 7\\); "
                     "marked places: .*clv_interrupts/end=1.*"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all, "fires: transition start_general_interrupt never fired"), "")
      << all_text(all);
  EXPECT_NE(matching(all, "never_fires: transition allocated of plan clv_interrupts fired at t=" +
                              kT + " s"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all,
                     "clicks_at_most: the operator clicked \\d+ times \\(at most 0 "
                     "allowed\\)"),
            "")
      << all_text(all);
}

TEST(MissionChecks, FailOnARunCutShort) {
  const CaseResult r = run_case("pond.yaml",
                                "  plan_completed: true\n  completed_within_s: 390\n"
                                "  all_locations_visited: true\n",
                                "sim: {duration_s: 40}\n");
  const auto all = messages(r);
  EXPECT_NE(matching(all,
                     "plan_completed: the plan did not complete \\(the run ended with "
                     "duration at t=40.00 s\\)"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all,
                     "completed_within_s: the plan did not complete \\(the run ended at "
                     "t=40.00 s\\), later than 390 s"),
            "")
      << all_text(all);
  EXPECT_NE(matching(all, "all_locations_visited: [0-3] of 4 locations visited; not visited: .*"),
            "")
      << all_text(all);
}

// --- Over seeds.

TEST(SeedChecks, AnExpectationFailingOnSomeSeedsReportsTheRate) {
  // Which boat visits R1 (drawn from the seed) depends on the seed.
  const CaseResult r = run_case("pond_pair.yaml",
                                "  seeds: 1..8\n  at_least: 90%\n"
                                "  visits: {alpha: [R1]}\n");
  ASSERT_EQ(r.seeds.size(), 8u);
  EXPECT_GT(r.passed_seeds, 0) << r.report();
  EXPECT_LT(r.passed_seeds, 8) << r.report();
  EXPECT_FALSE(r.passed);
  const std::string head = r.report_lines().at(0);
  const std::string pct = format_number(std::round(r.passed_seeds * 1000.0 / 8.0) / 10.0);
  EXPECT_NE(head.find("(" + std::to_string(r.passed_seeds) + " of 8 seeds passed, " + pct +
                      "%, needs 90%; 1 check)"),
            std::string::npos)
      << head;
  for (const SeedResult& s : r.seeds) {
    if (s.passed) continue;
    ASSERT_EQ(s.failures.size(), 1u);
    EXPECT_EQ(s.failures[0].message.rfind("visits: alpha did not visit R1", 0), 0u);
  }
  // The same seeds at a share they meet pass.
  const double share = 100.0 * r.passed_seeds / 8.0;
  const CaseResult lenient =
      run_case("pond_pair.yaml", "  seeds: 1..8\n  at_least: " + format_number(share) + "%\n" +
                                     "  visits: {alpha: [R1]}\n");
  EXPECT_TRUE(lenient.passed) << lenient.report();
}

TEST(SeedChecks, TheOptionsReplaceTheCasesSeeds) {
  TestOptions options;
  options.seeds = {4, 5};
  const std::string path = write_scenario(temp(), "seeds_option.yaml", "crash.yaml",
                                          "  seeds: [1]\n  battery_above: 0.5\n");
  const CaseResult r = run_scenario_test(path, options);
  ASSERT_EQ(r.seeds.size(), 2u);
  EXPECT_EQ(r.seeds[0].seed, 4u);
  EXPECT_EQ(r.seeds[1].seed, 5u);
  EXPECT_TRUE(r.passed) << r.report();
}

TEST(RunChecks, AFailingRunKeepsItsTraceAPassingOneNone) {
  TestOptions options;
  options.output_dir = temp().file("out");
  const std::string failing =
      write_scenario(temp(), "keeps.yaml", "crash.yaml", "  no_collisions: [boat]\n");
  const CaseResult r = run_scenario_test(failing, options);
  ASSERT_EQ(r.seeds.size(), 1u);
  EXPECT_FALSE(r.seeds[0].trace_path.empty());
  EXPECT_TRUE(r.seeds[0].trace_path.ends_with("_keeps.seed1.trace.jsonl")) << r.seeds[0].trace_path;
  const std::string passing =
      write_scenario(temp(), "clean.yaml", "crash.yaml", "  battery_above: 0.5\n");
  const CaseResult p = run_scenario_test(passing, options);
  EXPECT_TRUE(p.passed);
  EXPECT_TRUE(p.seeds.at(0).trace_path.empty());
}

}  // namespace
}  // namespace flotilla::expect

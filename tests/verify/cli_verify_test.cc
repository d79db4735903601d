// `flotilla plan verify`, `plan replay` and `plan export --pnml` through the real binary: verdict
// text, exit codes, counterexample files that replay to the reported marking, and the
// `path:line:col: error:` messages for bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/cli.h"
#include "tests/support/source_paths.h"

namespace flotilla::test_support {
namespace {

std::string repo(const std::string& relative) {
  return test_support::source_dir() + "/" + relative;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PlanVerifyCli, ShippedPlanIsEffectiveWhenNoBoatRunsFlat) {
  TempDir dir;
  const CliResult r = run_flotilla("plan verify " + repo("plans/clv_interrupts.yaml") +
                                       " --boats 1 --without-event ProxyPathFailed",
                                   dir);
  // Without ProxyPathFailed the recharge's `ran_flat` cannot fire: minimal fails (exit 1).
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("assuming the environment never sends: ProxyPathFailed"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("transition 'recharge/ran_flat' never fires"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("effective: holds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("interrupts_resumable: holds"), std::string::npos) << r.out;
}

TEST(PlanVerifyCli, UnknownEventClassIsRejected) {
  TempDir dir;
  const CliResult r = run_flotilla(
      "plan verify " + repo("plans/clv_standard.yaml") + " --without-event NoSuchEvent", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--without-event: 'NoSuchEvent' is not an input event class"),
            std::string::npos)
      << r.err;
}

TEST(PlanVerifyCli, DeadlockCounterexampleReplaysToItsMarking) {
  TempDir dir;
  const std::string plan = repo("tests/verify/data/deadlock.yaml");
  const CliResult r = run_flotilla("plan verify " + plan + " --boats 1 --out cx", dir);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("deadlock_free: FAILS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("deadlock#1/failed: P:boat0"), std::string::npos) << r.out;
  const std::string dot = slurp(dir.path() + "/cx/deadlock_free.dot");
  EXPECT_NE(dot.find("penwidth=4"), std::string::npos) << dot;
  const CliResult rp =
      run_flotilla("plan replay " + plan + " cx/deadlock_free.json --records cx/run.jsonl", dir);
  EXPECT_EQ(rp.code, 0) << rp.out << rp.err;
  EXPECT_NE(rp.out.find("reached the marking the trace reports"), std::string::npos) << rp.out;
  EXPECT_NE(slurp(dir.path() + "/cx/run.jsonl").find("\"firing\""), std::string::npos);
}

TEST(PlanVerifyCli, ReplayOfAnotherPlanDoesNotReachTheMarking) {
  TempDir dir;
  const CliResult r = run_flotilla(
      "plan verify " + repo("tests/verify/data/deadlock.yaml") + " --boats 1 --out cx", dir);
  ASSERT_EQ(r.code, 1) << r.out << r.err;
  const CliResult rp = run_flotilla(
      "plan replay " + repo("plans/clv_standard.yaml") + " cx/deadlock_free.json", dir);
  EXPECT_EQ(rp.code, 1) << rp.out << rp.err;
  EXPECT_NE(rp.err.find("does not reach the marking"), std::string::npos) << rp.err;
}

TEST(PlanVerifyCli, BadTraceIsReportedWithLineAndColumn) {
  TempDir dir;
  {
    std::ofstream out(dir.path() + "/bad.json");
    out << "{\"flotilla_counterexample\": 1, \"boats\": 1,\n"
           " \"steps\": [{\"event\": \"ProxyPathCompleted\", \"proxies\": [\"boat7\"]}]}\n";
  }
  const CliResult r =
      run_flotilla("plan replay " + repo("plans/clv_standard.yaml") + " bad.json", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.json:2:56: error: step.proxies: unknown boat 'boat7'"),
            std::string::npos)
      << r.err;
}

TEST(PlanVerifyCli, ExportOfAPlanWithBoatsIsALocatedError) {
  TempDir dir;
  const CliResult r =
      run_flotilla("plan export " + repo("plans/clv_standard.yaml") + " --pnml", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("clv_standard.yaml:49:12: error: requirement 'all RT' of transition "
                       "'boats_selected' is not `>= n G`; the plan does not fit a P/T net"),
            std::string::npos)
      << r.err;
}

TEST(PlanVerifyCli, ExportWritesPnml) {
  TempDir dir;
  const CliResult r = run_flotilla(
      "plan export " + repo("tests/verify/data/generic_counter.yaml") + " --pnml -o net.pnml", dir);
  EXPECT_EQ(r.code, 0) << r.err;
  const std::string pnml = slurp(dir.path() + "/net.pnml");
  EXPECT_NE(pnml.find("grammar/ptnet"), std::string::npos) << pnml;
  EXPECT_NE(pnml.find("<place id=\"p_idle\">"), std::string::npos) << pnml;
}

TEST(PlanVerifyCli, BadOptionIsRejected) {
  TempDir dir;
  const CliResult r =
      run_flotilla("plan verify " + repo("plans/clv_standard.yaml") + " --boats 9", dir);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("--boats"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace flotilla::test_support

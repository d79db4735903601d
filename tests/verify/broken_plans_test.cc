// The broken plan variants of tests/verify/data: each is caught by the property it breaks, with
// the right counterexample (the shortest step sequence and the marking it reaches).
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/verify/verify_test_util.h"

namespace flotilla::verify::testing {
namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

bool has_line(const std::vector<std::string>& lines, const std::string& line) {
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

TEST(BrokenPlans, NeverFiringTransitionIsNamedWithItsLocation) {
  const Verified v = verify_plan("tests/verify/data/never_fires.yaml", 2);
  ASSERT_TRUE(v.space.complete);
  const PropertyResult& m = v.get("minimal");
  EXPECT_EQ(m.verdict, Verdict::kFails);
  ASSERT_EQ(m.details.size(), 1u) << joined(m.details);
  EXPECT_EQ(m.details[0], repo_path("tests/verify/data/never_fires.yaml") +
                              ":32:5: transition 'never_fires/recount' never fires");
  EXPECT_EQ(v.get("effective").verdict, Verdict::kHolds);
  const std::string dot = counterexample_dot(v.space, m);
  EXPECT_NE(dot.find("t2 [color=red, penwidth=4, style=\"filled,dashed\""), std::string::npos)
      << dot;
}

TEST(BrokenPlans, InterruptThatKeepsTheBoatsIsNotResumable) {
  VerifyOptions o;
  o.boats = 1;
  o.without_events = {"ProxyPathFailed"};  // so that only the interrupt is at fault
  const StateSpace space = explore(load("tests/verify/data/interrupt_lost.yaml"), o);
  const VerifyReport report = check_properties(space);
  const PropertyResult& r = *report.find("interrupts_resumable");
  ASSERT_EQ(r.verdict, Verdict::kFails) << r.summary;
  EXPECT_EQ(
      r.summary,
      "boat0 returned by recharge into interrupt_lost/recharge never gets back to "
      "interrupt_lost/execute, interrupt_lost/proxy_interrupt (nor to the end of the mission)");
  const Counterexample cx = counterexample_of(space, r);
  // Selected, interrupted, at the charger, battery swapped (recharge.yaml's timer): returned.
  ASSERT_EQ(cx.steps.size(), 4u) << counterexample_text(cx);
  EXPECT_EQ(cx.steps[1].event.class_name, "ProxyInterruptReceived");
  EXPECT_EQ(cx.steps[2].event.class_name, "ProxyPathCompleted");
  EXPECT_EQ(cx.steps[3].kind, EnvironmentStep::Kind::kTimer);
  EXPECT_TRUE(has_line(cx.marking, "interrupt_lost#1/lost: P:boat0")) << joined(cx.marking);
  EXPECT_EQ(report.find("effective")->verdict, Verdict::kFails);
}

TEST(BrokenPlans, MissingEndEdgeMakesTheGoalUnreachableFromTheStart) {
  const Verified v = verify_plan("tests/verify/data/missing_end.yaml", 1);
  const PropertyResult& e = v.get("effective");
  ASSERT_EQ(e.verdict, Verdict::kFails);
  const Counterexample cx = counterexample_of(v.space, e);
  EXPECT_TRUE(cx.steps.empty()) << counterexample_text(cx);  // already the initial marking
  EXPECT_TRUE(has_line(cx.marking, "missing_end#1/start: G P:boat0")) << joined(cx.marking);
  const PropertyResult& d = v.get("deadlock_free");
  ASSERT_EQ(d.verdict, Verdict::kFails);
  const Counterexample dx = counterexample_of(v.space, d);
  EXPECT_EQ(dx.steps.size(), 2u) << counterexample_text(dx);
  EXPECT_TRUE(has_line(dx.marking, "missing_end#1/finished: P:boat0")) << joined(dx.marking);
}

TEST(BrokenPlans, UnboundedLoopExceedsTheTokenBound) {
  const Verified v = verify_plan("tests/verify/data/unbounded_loop.yaml", 1, /*token_bound=*/4);
  EXPECT_FALSE(v.space.complete);
  const PropertyResult& b = v.get("bounded");
  ASSERT_EQ(b.verdict, Verdict::kFails);
  EXPECT_EQ(b.summary,
            "place unbounded_loop/signal_log holds 5 tokens, over the bound of 4 (--token-bound)");
  const Counterexample cx = counterexample_of(v.space, b);
  ASSERT_EQ(cx.steps.size(), 6u) << counterexample_text(cx);  // select, then five SignalLow
  for (std::size_t i = 1; i < cx.steps.size(); ++i) {
    EXPECT_EQ(cx.steps[i].event.class_name, "SignalLow");
  }
  EXPECT_TRUE(has_line(cx.marking, "unbounded_loop#1/signal_log: G G G G G")) << joined(cx.marking);
}

TEST(BrokenPlans, DeadlockIsFoundWithTheShortestPath) {
  const Verified v = verify_plan("tests/verify/data/deadlock.yaml", 1);
  ASSERT_TRUE(v.space.complete);
  const PropertyResult& d = v.get("deadlock_free");
  ASSERT_EQ(d.verdict, Verdict::kFails);
  const Counterexample cx = counterexample_of(v.space, d);
  ASSERT_EQ(cx.steps.size(), 2u) << counterexample_text(cx);
  EXPECT_EQ(cx.steps[0].event.class_name, "OperatorSelectsBoatList");
  EXPECT_EQ(cx.steps[1].event.class_name, "ProxyPathFailed");
  EXPECT_EQ(cx.marking, std::vector<std::string>{"deadlock#1/failed: P:boat0"});
  EXPECT_EQ(v.get("minimal").verdict, Verdict::kHolds);
  EXPECT_EQ(v.get("bounded").verdict, Verdict::kHolds);
}

TEST(BrokenPlans, DroppedReplyIsReported) {
  const Verified v = verify_plan("tests/verify/data/dropped_event.yaml", 1);
  const PropertyResult& d = v.get("no_dropped_events");
  ASSERT_EQ(d.verdict, Verdict::kFails);
  EXPECT_EQ(d.summary,
            "AllocationRequest sent by dropped_event/allocate expects a reply that no transition "
            "out of the place listens for");
  const Counterexample cx = counterexample_of(v.space, d);
  ASSERT_EQ(cx.steps.size(), 1u) << counterexample_text(cx);
  EXPECT_EQ(v.get("minimal").verdict, Verdict::kFails);
}

}  // namespace
}  // namespace flotilla::verify::testing

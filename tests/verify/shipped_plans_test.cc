// Every plan in plans/ verified (docs/plan-verification.md), for two boats (and one boat for
// clv_interrupts_reassign, whose space is larger): all six properties hold. Three plans let a boat
// run flat (ProxyPathFailed) into `stranded`, a place with no way out that the plan declares
// `terminal: true` (the run ends there, docs/mission-format.md); the verifier accepts such states
// as ends because the plan says so, and a variant that does not declare it is still not effective.
#include <gtest/gtest.h>

#include "tests/support/temp_dir.h"
#include "tests/verify/verify_test_util.h"

namespace flotilla::verify::testing {
namespace {

struct Expected {
  const char* plan;
  int boats;
  bool may_strand;  // a boat may run flat into a terminal `stranded` place
};

class ShippedPlan : public ::testing::TestWithParam<Expected> {};

std::string report_text(const Verified& v) {
  std::string s;
  for (const PropertyResult& r : v.report.properties) {
    s += r.name + " " + to_string(r.verdict) + ": " + r.summary + "\n";
    for (const std::string& d : r.details) s += "  " + d + "\n";
  }
  return s;
}

std::size_t terminal_states(const StateSpace& space) {
  std::size_t n = 0;
  for (const StateNode& node : space.nodes) n += node.terminal ? 1 : 0;
  return n;
}

TEST_P(ShippedPlan, HoldsEveryProperty) {
  const Expected e = GetParam();
  const Verified v = verify_plan(e.plan, e.boats);
  ASSERT_TRUE(v.space.complete) << v.space.nodes.size() << " states";
  EXPECT_TRUE(v.report.all_hold()) << report_text(v);
  for (const char* name : {"minimal", "effective", "bounded", "deadlock_free",
                           "interrupts_resumable", "no_dropped_events"}) {
    EXPECT_EQ(v.get(name).verdict, Verdict::kHolds) << name << "\n" << report_text(v);
  }
  EXPECT_EQ(terminal_states(v.space) > 0, e.may_strand) << report_text(v);
}

TEST_P(ShippedPlan, IsEffectiveWhenNoBoatRunsFlat) {
  const Expected e = GetParam();
  VerifyOptions o;
  o.boats = e.boats;
  o.without_events = {"ProxyPathFailed"};
  const StateSpace space = explore(load(e.plan), o);
  Verified v{space, check_properties(space)};
  ASSERT_TRUE(v.space.complete);
  EXPECT_EQ(v.get("effective").verdict, Verdict::kHolds) << report_text(v);
  EXPECT_EQ(v.get("deadlock_free").verdict, Verdict::kHolds) << report_text(v);
  EXPECT_EQ(terminal_states(v.space), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Plans, ShippedPlan,
    ::testing::Values(Expected{"plans/clv_standard.yaml", 2, true},
                      Expected{"plans/clv_interrupts.yaml", 2, true},
                      Expected{"plans/clv_interrupts_reassign.yaml", 2, true},
                      Expected{"plans/clv_dangerous_area.yaml", 2, false},
                      Expected{"plans/connect_station_keep.yaml", 2, false},
                      Expected{"plans/assemble.yaml", 2, false},
                      Expected{"plans/recharge.yaml", 2, true},
                      Expected{"plans/station_relocate.yaml", 2, false},
                      Expected{"plans/traverse_area_standalone.yaml", 2, false},
                      Expected{"plans/traverse_dangerous_area.yaml", 2, false}),
    [](const ::testing::TestParamInfo<Expected>& param_info) {
      std::string name = param_info.param.plan + 6;  // without "plans/"
      name = name.substr(0, name.size() - 5);        // without ".yaml"
      return name;
    });

// clv_interrupts_reassign before the fix of its allocation round (take 1 G, consume 1 G): generic
// tokens pile up in `allocate` (with one boat the space never closes). Shown with a token bound of
// 3: the shortest run past it, 12 steps.
TEST(ShippedPlanReassign, BeforeTheFixGenericTokensPileUpInAllocate) {
  const Verified v =
      verify_plan("tests/verify/data/reassign_take_one_g.yaml", 1, /*token_bound=*/3);
  const PropertyResult& b = v.get("bounded");
  ASSERT_EQ(b.verdict, Verdict::kFails);
  EXPECT_EQ(b.summary,
            "place reassign_take_one_g/allocate holds 4 tokens, over the bound of 3 "
            "(--token-bound)");
  const Counterexample cx = counterexample_of(v.space, b);
  EXPECT_EQ(cx.steps.size(), 12u) << counterexample_text(cx);
  EXPECT_EQ(cx.marking.front(), "reassign_take_one_g#1/allocate: G G P:boat0 G")
      << counterexample_text(cx);
}

// A `stranded` place the plan does not declare terminal is a marking the goal cannot be reached
// from: the verifier accepts a dead end only where the plan declares it.
TEST(StrandedPlace, UndeclaredIsNotEffective) {
  const Verified v = verify_plan("tests/verify/data/stranded_undeclared.yaml", 2);
  ASSERT_TRUE(v.space.complete);
  EXPECT_EQ(terminal_states(v.space), 0u);
  const PropertyResult& eff = v.get("effective");
  ASSERT_EQ(eff.verdict, Verdict::kFails) << report_text(v);
  const Counterexample cx = counterexample_of(v.space, eff);
  ASSERT_EQ(cx.steps.size(), 5u) << counterexample_text(cx);
  EXPECT_EQ(cx.steps.back().event.class_name, "ProxyPathFailed") << counterexample_text(cx);
  bool stranded = false;
  for (const std::string& m : cx.marking)
    stranded = stranded || m.find("/stranded: P:boat0") != std::string::npos;
  EXPECT_TRUE(stranded) << counterexample_text(cx);
  EXPECT_EQ(v.get("deadlock_free").verdict, Verdict::kFails) << report_text(v);
}

TEST(TerminalPlace, IsNeitherStartNorEnd) {
  test_support::TempDir dir;
  const std::string path = dir.write("bad.yaml",
                                     "flotilla_plan: 1\n"
                                     "name: bad\n"
                                     "places:\n"
                                     "  - {name: a, start: true}\n"
                                     "  - {name: b, end: true, terminal: true}\n"
                                     "transitions:\n"
                                     "  - {name: t, from: {a: \">= 1 G\"}, to: {b: take 1 G}}\n");
  DiagnosticSink sink;
  EXPECT_FALSE(spn::load_plan(path, catalogue(), sink));
  std::string text;
  for (const Diagnostic& d : sink.diagnostics()) text += d.format() + "\n";
  EXPECT_NE(
      text.find("bad.yaml:5:36: error: a terminal place (a failure end) cannot be an end place"),
      std::string::npos)
      << text;
}

}  // namespace
}  // namespace flotilla::verify::testing

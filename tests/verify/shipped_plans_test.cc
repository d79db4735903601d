// Every plan in plans/ verified (docs/plan-verification.md), for two boats
// (clv_interrupts_reassign: its own test at the end). Every shipped plan is
// minimal. Three are not effective under the full environment, for one reason: a boat whose path
// fails (ProxyPathFailed: it ran flat) is `stranded`, a place with no way out by design (the run
// ends there, docs/mission-format.md), so the goal is unreachable from that marking. The tests pin
// that counterexample exactly, and check that they are effective when no boat runs flat
// (--without-event ProxyPathFailed). The property is not weakened: the failure is reported.
#include <gtest/gtest.h>

#include "tests/verify/verify_test_util.h"

namespace flotilla::verify::testing {
namespace {

struct Expected {
  const char* plan;
  int boats;
  bool effective;  // under the full environment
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

TEST_P(ShippedPlan, IsMinimalBoundedAndResumable) {
  const Expected e = GetParam();
  const Verified v = verify_plan(e.plan, e.boats);
  ASSERT_TRUE(v.space.complete) << v.space.nodes.size() << " states";
  EXPECT_EQ(v.get("minimal").verdict, Verdict::kHolds) << report_text(v);
  EXPECT_EQ(v.get("bounded").verdict, Verdict::kHolds) << report_text(v);
  EXPECT_EQ(v.get("interrupts_resumable").verdict, Verdict::kHolds) << report_text(v);
  EXPECT_EQ(v.get("no_dropped_events").verdict, Verdict::kHolds) << report_text(v);
  const PropertyResult& eff = v.get("effective");
  if (e.effective) {
    EXPECT_EQ(eff.verdict, Verdict::kHolds) << report_text(v);
    EXPECT_EQ(v.get("deadlock_free").verdict, Verdict::kHolds) << report_text(v);
    return;
  }
  ASSERT_EQ(eff.verdict, Verdict::kFails) << report_text(v);
  const Counterexample cx = counterexample_of(v.space, eff);
  ASSERT_FALSE(cx.steps.empty());
  EXPECT_EQ(cx.steps.back().event.class_name, "ProxyPathFailed") << counterexample_text(cx);
  bool stranded = false;
  for (const std::string& m : cx.marking)
    stranded = stranded || m.find("/stranded: ") != std::string::npos;
  EXPECT_TRUE(stranded) << counterexample_text(cx);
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
}

INSTANTIATE_TEST_SUITE_P(Plans, ShippedPlan,
                         ::testing::Values(Expected{"plans/clv_standard.yaml", 2, false},
                                           Expected{"plans/clv_interrupts.yaml", 2, false},
                                           Expected{"plans/clv_dangerous_area.yaml", 2, true},
                                           Expected{"plans/connect_station_keep.yaml", 2, true},
                                           Expected{"plans/assemble.yaml", 2, true},
                                           Expected{"plans/recharge.yaml", 2, false},
                                           Expected{"plans/station_relocate.yaml", 2, true},
                                           Expected{"plans/traverse_area_standalone.yaml", 2, true},
                                           Expected{"plans/traverse_dangerous_area.yaml", 2, true}),
                         [](const ::testing::TestParamInfo<Expected>& param_info) {
                           std::string name = param_info.param.plan + 6;  // without "plans/"
                           name = name.substr(0, name.size() - 5);        // without ".yaml"
                           return name;
                         });

// clv_interrupts_reassign: even for one boat the space is not finite within 200000 states. Every
// pull-out adds a generic token to `allocate` (`allocate: [take all P, add 1 G]`) and a
// ProxyInterruptReceived heard while the boat is elsewhere stays received (R6) and fires again the
// moment it is back in `execute`, so generic tokens pile up in allocate. Pinned here with a token
// bound of 3; the verdict for the whole plan is therefore not decided (docs, notes).
TEST(ShippedPlanReassign, GenericTokensPileUpInAllocate) {
  const Verified v = verify_plan("plans/clv_interrupts_reassign.yaml", 1, /*token_bound=*/3);
  EXPECT_EQ(v.get("minimal").verdict, Verdict::kHolds);
  const PropertyResult& b = v.get("bounded");
  ASSERT_EQ(b.verdict, Verdict::kFails);
  EXPECT_EQ(b.summary,
            "place clv_interrupts_reassign/allocate holds 4 tokens, over the bound of 3 "
            "(--token-bound)");
  const Counterexample cx = counterexample_of(v.space, b);
  EXPECT_EQ(cx.steps.size(), 12u) << counterexample_text(cx);
  EXPECT_EQ(cx.marking.front(), "clv_interrupts_reassign#1/allocate: G G P:boat0 G")
      << counterexample_text(cx);
}

}  // namespace
}  // namespace flotilla::verify::testing

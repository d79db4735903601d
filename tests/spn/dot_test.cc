// DOT export: places, transitions, requirement labels, and a marking coloured by boat.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/spn/dot_export.h"
#include "tests/spn/clv_harness.h"

namespace flotilla::spn {
namespace {

using ::testing::HasSubstr;

TEST(Dot, PlanStructure) {
  auto lib = testing::repo_plan("clv_interrupts.yaml");
  ASSERT_TRUE(lib);
  const std::string dot = to_dot(*lib, 0);
  EXPECT_THAT(dot, HasSubstr("digraph \"clv_interrupts\" {"));
  EXPECT_THAT(dot,
              HasSubstr("<B>start</B><BR/><FONT POINT-SIZE=\"10\">OperatorSelectBoatList</FONT>"));
  EXPECT_THAT(dot, HasSubstr("fillcolor=\"#b6e3b6\""));  // start
  EXPECT_THAT(dot, HasSubstr("fillcolor=\"#f4b6b6\""));  // end
  EXPECT_THAT(dot, HasSubstr("[recharge]"));
  EXPECT_THAT(dot, HasSubstr("ProxyPathCompleted (blocking)"));
  EXPECT_THAT(dot, HasSubstr("[label=\"take all RT\\ntake 1 G\"]"));
  EXPECT_THAT(dot, HasSubstr("[label=\"absent P\"]"));
  EXPECT_EQ(dot.back(), '\n');
}

TEST(Dot, MarkingColouredByBoat) {
  auto lib = testing::repo_plan("clv_interrupts.yaml");
  testing::Harness h(lib);
  const InstanceId m = testing::run_to_execute(h);
  const DotMarking marking = marking_of(h.rt, m);
  const std::string dot = to_dot(*lib, 0, &marking);
  EXPECT_THAT(dot, HasSubstr("<FONT COLOR=\"#e41a1c\">&#9679; b0</FONT>"));
  EXPECT_THAT(dot, HasSubstr("<FONT COLOR=\"#377eb8\">&#9679; b1</FONT>"));
  EXPECT_THAT(dot, HasSubstr("<FONT COLOR=\"#000000\">&#9679; G</FONT>"));
}

TEST(Dot, IdenticalTokensAreCounted) {
  auto lib = testing::repo_plan("clv_standard.yaml");
  DotMarking marking;
  marking[0] = {{"G", -1}, {"G", -1}, {"G", -1}};
  EXPECT_THAT(to_dot(*lib, 0, &marking), HasSubstr("&#9679; G x3</FONT>"));
}

}  // namespace
}  // namespace flotilla::spn

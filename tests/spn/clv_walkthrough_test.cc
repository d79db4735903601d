// The thesis' walkthrough of the CLV plan (Fig. 4.2, markings of Fig. 4.3): 1 generic + 3 proxy
// tokens at the start; after the operator selects the boats they move on; in ProxyExecutePath each
// boat follows its own path; the plan ends when all have finished.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/spn/dot_export.h"
#include "tests/spn/clv_harness.h"

namespace flotilla::spn {
namespace {

using testing::Harness;
using ::testing::HasSubstr;

TEST(ClvWalkthrough, Figure43) {
  auto lib = testing::repo_plan("clv_standard.yaml");
  ASSERT_TRUE(lib);
  Harness h(lib);
  const ProxyId b0 = h.rt.add_proxy("b0");
  const ProxyId b1 = h.rt.add_proxy("b1");
  const ProxyId b2 = h.rt.add_proxy("b2");
  const InstanceId m = h.rt.start();

  // (a) Initial marking: one generic token and a proxy token per boat in the start place.
  EXPECT_EQ(h.marking(m, "start"), "G P:b0 P:b1 P:b2");
  const OutputEvent& select = h.last("OperatorSelectBoatList");
  EXPECT_EQ(select.tokens.size(), 4u) << "the operator is offered the tokens that entered";
  const DotMarking marking_a = marking_of(h.rt, m);
  const std::string dot_a = to_dot(*lib, 0, &marking_a);
  EXPECT_THAT(dot_a, HasSubstr("&#9679; b0"));

  // (b) The operator selects the boats: all three move on with the generic token.
  h.reply("OperatorSelectsBoatList", select.id, {b0, b1, b2});
  EXPECT_EQ(h.marking(m, "start"), "");
  EXPECT_EQ(h.marking(m, "create_locations"), "P:b0 P:b1 P:b2 G");

  h.reply("OperatorCreatedLocations", h.last("OperatorCreateLocations").id, {},
          {{"locations", Value::points({{10, 0}, {20, 0}, {0, 10}})}});
  EXPECT_EQ(h.last("AllocationRequest").field("locations")->value,
            Value::points({{10, 0}, {20, 0}, {0, 10}}));
  h.reply("AllocationResponse", h.last("AllocationRequest").id, {},
          {{"assignment", Value::proxy_paths(testing::three_paths())}});
  h.reply("PathResponse", h.last("PathRequest").id, {},
          {{"paths", Value::proxy_paths(testing::three_paths())}});

  // (c) In ProxyExecutePath every boat executes its own path.
  EXPECT_EQ(h.marking(m, "execute"), "P:b0 P:b1 P:b2");
  const OutputEvent& exec = h.last("ProxyExecutePath");
  EXPECT_EQ(exec.tokens.size(), 3u);
  const ProxyPaths& paths = exec.field("paths")->value->as_proxy_paths();
  EXPECT_EQ(paths.at(b1), (std::vector<Point>{{0, 10}, {0, 20}}));

  // The plan ends only when all boats finished their paths.
  h.reply("ProxyPathCompleted", exec.id, {b1});
  h.reply("ProxyPathCompleted", exec.id, {b0});
  EXPECT_EQ(h.rt.status(m), InstanceStatus::kRunning);
  EXPECT_EQ(h.marking(m, "end"), "");
  h.reply("ProxyPathCompleted", exec.id, {b2});
  EXPECT_EQ(h.rt.status(m), InstanceStatus::kCompleted);
  EXPECT_EQ(h.marking(m, "end"), "P:b0 P:b1 P:b2");
  EXPECT_EQ(h.rt.live_outputs(), 0u);
}

TEST(ClvWalkthrough, UnselectedBoatsStayBehind) {
  Harness h(testing::repo_plan("clv_standard.yaml"));
  const ProxyId b0 = h.rt.add_proxy("b0");
  h.rt.add_proxy("b1");
  const InstanceId m = h.rt.start();
  h.reply("OperatorSelectsBoatList", h.last("OperatorSelectBoatList").id, {b0});
  EXPECT_EQ(h.marking(m, "start"), "P:b1");
  EXPECT_EQ(h.marking(m, "create_locations"), "P:b0 G");
}

}  // namespace
}  // namespace flotilla::spn

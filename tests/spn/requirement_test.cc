// The compact edge-requirement syntax: every form parses and prints back the same; bad forms say
// why.
#include "engine/spn/requirement.h"

#include <gtest/gtest.h>

namespace flotilla::spn {
namespace {

TEST(Requirement, IncomingFormsRoundTrip) {
  for (const char* text : {"absent P", ">= 1 G", "< 2 T", "all RT", ">= 3 any", ">= 1 SMT",
                           "absent task:survey", "none"}) {
    InParse p = parse_in_requirement(text);
    ASSERT_TRUE(p.req) << text << ": " << p.error;
    EXPECT_EQ(to_string(*p.req), text);
  }
}

TEST(Requirement, OutgoingFormsRoundTrip) {
  for (const char* text : {"take all RT", "consume 1 G", "add 2 G", "take all P", "add all T",
                           "take 1 task:survey", "take all SMT", "consume all any"}) {
    OutParse p = parse_out_requirement(text);
    ASSERT_TRUE(p.req) << text << ": " << p.error;
    EXPECT_EQ(to_string(*p.req), text);
  }
}

TEST(Requirement, LongCriterionNames) {
  EXPECT_EQ(to_string(*parse_in_requirement(">= 1 Generic").req), ">= 1 G");
  EXPECT_EQ(to_string(*parse_out_requirement("take all RelevantToken").req), "take all RT");
  EXPECT_EQ(to_string(*parse_out_requirement("take all SubMissionToken").req), "take all SMT");
  EXPECT_EQ(to_string(*parse_in_requirement("absent AnyProxy").req), "absent P");
}

TEST(Requirement, BadFormsExplainThemselves) {
  EXPECT_EQ(parse_in_requirement("take all RT").error,
            "'take all RT' is an outgoing requirement; incoming edges only guard");
  EXPECT_EQ(parse_out_requirement(">= 1 G").error,
            "'>= 1 G' is an incoming requirement; outgoing edges move tokens");
  EXPECT_EQ(parse_in_requirement(">= x G").error, "'x' is not a token count");
  EXPECT_EQ(parse_in_requirement(">= 1 Q").error, "unknown token criterion 'Q'");
  EXPECT_EQ(parse_in_requirement("all P").error,
            "'all' as an incoming requirement only applies to RT (relevant tokens)");
  EXPECT_EQ(parse_out_requirement("take 0 G").error,
            "'0' is not a token count (all or a number >= 1)");
  EXPECT_EQ(parse_out_requirement("grab all P").error, "unknown action 'grab'");
}

}  // namespace
}  // namespace flotilla::spn

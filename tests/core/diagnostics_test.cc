// Diagnostics: the path:line:col format every loader's errors rely on.
#include "engine/core/diagnostics.h"

#include <gtest/gtest.h>

namespace flotilla {
namespace {

TEST(Diagnostics, FormatsPathLineColumnAndHint) {
  Diagnostic d{Severity::kError,
               {"worlds/lake.yaml", 12, 5},
               "unknown key 'curent'",
               "did you mean 'current'?"};
  EXPECT_EQ(d.format(),
            "worlds/lake.yaml:12:5: error: unknown key 'curent'\n  hint: did you mean 'current'?");
}

TEST(Diagnostics, WarningWithoutLocation) {
  Diagnostic d{Severity::kWarning, {"plan.yaml", 0, 0}, "no end place", ""};
  EXPECT_EQ(d.format(), "plan.yaml: warning: no end place");
}

TEST(Diagnostics, SinkThrowsAllErrorsAtOnce) {
  DiagnosticSink sink;
  sink.warning({"a.yaml", 1, 1}, "w");
  EXPECT_NO_THROW(sink.throw_if_errors());
  sink.error({"a.yaml", 2, 3}, "first");
  sink.error({"a.yaml", 4, 1}, "second");
  try {
    sink.throw_if_errors();
    FAIL() << "expected LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.diagnostics().size(), 3u);
    EXPECT_STREQ(e.what(),
                 "a.yaml:1:1: warning: w\na.yaml:2:3: error: first\na.yaml:4:1: error: second");
  }
}

TEST(Diagnostics, ClosestMatchSuggestsNearNamesOnly) {
  EXPECT_EQ(closest_match("curent", {"current", "wind", "boats"}), "current");
  EXPECT_EQ(closest_match("zzzzzzzz", {"current", "wind"}), "");
}

TEST(Diagnostics, DidYouMeanIsTheOneHintForUnknownNames) {
  EXPECT_EQ(did_you_mean("plannar", {"full", "planar"}), "did you mean 'planar'?");
  EXPECT_EQ(did_you_mean("zzz", {"full", "planar"}), "one of: full, planar");
  EXPECT_EQ(did_you_mean("zzz", {"a1", "b2"}, "allowed keys"), "allowed keys: a1, b2");
  EXPECT_EQ(did_you_mean("zzz", {}), "there are none");
  std::vector<std::string> many;
  for (int i = 0; i < 25; ++i) many.push_back("location" + std::to_string(i));
  const std::string hint = did_you_mean("qqqqqqqqqqqqqqqqqqqqqq", many);
  EXPECT_EQ(hint.substr(0, 30), "one of: location0, location1, ");
  EXPECT_NE(hint.find("location19, ... (25 in all)"), std::string::npos) << hint;
  EXPECT_EQ(hint.find("location20"), std::string::npos) << hint;
}

TEST(Diagnostics, FormatNumberIsShortAndRound) {
  EXPECT_EQ(format_number(12.5), "12.5");
  EXPECT_EQ(format_number(-3), "-3");
  EXPECT_EQ(format_number(1e300), "1e+300");
  EXPECT_EQ(format_number(1.0 / 240.0), "0.00416667");
}

}  // namespace
}  // namespace flotilla

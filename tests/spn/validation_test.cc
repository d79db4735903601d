// Every load-time error and warning of a plan file, checked with its text, file, line and column.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "tests/spn/spn_test_util.h"
#include "tests/support/source_paths.h"

namespace flotilla::spn {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

std::string messages(const std::string& name, const std::string& yaml) {
  return testing::load_messages(name, yaml);
}

// A valid plan; each case replaces one line of it (line 3 is free for variables and tasks).
constexpr const char* kValid = R"(flotilla_plan: 1
name: v
# line 3
places:
  - {name: start, start: true}
  - {name: end, end: true}
transitions:
  - name: go
    inputs: [CheckReturn]
    from: {start: ">= 1 G"}
    to: {end: take 1 G}
)";

std::string with_line(int line, const std::string& replacement, std::string text = kValid) {
  std::size_t pos = 0;
  for (int i = 1; i < line; ++i) pos = text.find('\n', pos) + 1;
  const std::size_t end = text.find('\n', pos);
  return text.replace(pos, end - pos, replacement);
}

constexpr const char* kNoPathHint = "\n  hint: tokens that reach it can never finish the plan\n";

TEST(Validation, TheBasePlanIsClean) {
  EXPECT_EQ(messages("valid.yaml", kValid), "");
}

TEST(Validation, YamlSyntaxError) {
  EXPECT_THAT(messages("syntax.yaml", with_line(2, "name: [unclosed")),
              MatchesRegex("builtin:test/syntax\\.yaml:[0-9]+:[0-9]+: error: [^\n]+\n"));
}

TEST(Validation, UnsupportedVersion) {
  EXPECT_EQ(messages("version.yaml", with_line(1, "flotilla_plan: 2")),
            "builtin:test/version.yaml:1:16: error: unsupported plan format version 2 (this build "
            "reads version 1)\n");
}

TEST(Validation, MissingVersion) {
  EXPECT_EQ(messages("noversion.yaml", with_line(1, "# no version")),
            "builtin:test/noversion.yaml:2:1: error: plan is missing the key 'flotilla_plan'\n");
}

TEST(Validation, UnknownKey) {
  EXPECT_EQ(messages("unknown_key.yaml", with_line(3, "nmae: w")),
            "builtin:test/unknown_key.yaml:3:1: error: unknown key 'nmae' in plan\n"
            "  hint: did you mean 'name'?\n");
}

TEST(Validation, WrongType) {
  EXPECT_EQ(messages("wrong_type.yaml", with_line(5, "  - {name: start, start: maybe}")),
            "builtin:test/wrong_type.yaml:5:26: error: place.start must be true or false, got "
            "'maybe'\n");
}

TEST(Validation, DuplicatePlace) {
  EXPECT_EQ(messages("dup.yaml", with_line(6, "  - {name: start}\n  - {name: end, end: true}")),
            "builtin:test/dup.yaml:6:12: error: duplicate place 'start'\n");
}

TEST(Validation, UnknownPlace) {
  EXPECT_EQ(messages("dangling.yaml", with_line(10, "    from: {strat: \">= 1 G\"}")),
            "builtin:test/dangling.yaml:10:12: error: unknown place 'strat'\n"
            "  hint: did you mean 'start'?\n");
}

TEST(Validation, UnknownVariable) {
  EXPECT_EQ(messages("novar.yaml", with_line(5,
                                             "  - {name: start, start: true, outputs: [{event: "
                                             "AllocationRequest, fields: {locations: $locs}}]}")),
            "builtin:test/novar.yaml:5:89: error: unknown variable 'locs'\n"
            "  hint: there are none\n");
}

TEST(Validation, NoStartPlace) {
  EXPECT_EQ(messages("nostart.yaml", with_line(5, "  - {name: start}")),
            "builtin:test/nostart.yaml:1:1: error: plan 'v' has no start place\n"
            "  hint: mark exactly one place with `start: true`\n");
}

TEST(Validation, SeveralStartPlaces) {
  EXPECT_EQ(messages("twostart.yaml",
                     with_line(6, "  - {name: other, start: true}\n  - {name: end, end: true}")),
            std::string("builtin:test/twostart.yaml:6:5: error: several start places: 'start' and "
                        "'other'\n  hint: a plan has exactly one start place\n"
                        "builtin:test/twostart.yaml:6:5: warning: place 'other' is unreachable "
                        "from the start place 'start'\n"
                        "builtin:test/twostart.yaml:6:5: warning: place 'other' has no path to an "
                        "end place or an abort") +
                kNoPathHint);
}

TEST(Validation, NoEndPlace) {
  EXPECT_EQ(messages("noend.yaml", with_line(6, "  - {name: end}")),
            std::string("builtin:test/noend.yaml:1:1: error: plan 'v' has no end place\n"
                        "  hint: mark at least one place with `end: true`\n"
                        "builtin:test/noend.yaml:5:5: warning: place 'start' has no path to an end "
                        "place or an abort") +
                kNoPathHint +
                "builtin:test/noend.yaml:6:5: warning: place 'end' has no path to an end place or "
                "an abort" +
                kNoPathHint);
}

TEST(Validation, StartPlaceThatIsAlsoAnEnd) {
  EXPECT_THAT(messages("startend.yaml", with_line(5, "  - {name: start, start: true, end: true}")),
              HasSubstr("builtin:test/startend.yaml:5:5: error: place 'start' is both the start "
                        "place and an end place\n"));
}

TEST(Validation, TransitionWithoutInputEdges) {
  EXPECT_EQ(messages("noinput.yaml", with_line(10, "")),
            std::string("builtin:test/noinput.yaml:8:5: error: transition 'go' has no input edges\n"
                        "  hint: add `from: {PLACE: REQUIREMENT}`\n"
                        "builtin:test/noinput.yaml:6:5: warning: place 'end' is unreachable from "
                        "the start place 'start'\n"
                        "builtin:test/noinput.yaml:5:5: warning: place 'start' has no path to an "
                        "end place or an abort") +
                kNoPathHint);
}

TEST(Validation, UnknownEventClass) {
  EXPECT_EQ(messages("noclass.yaml", with_line(9, "    inputs: [ChekReturn]")),
            "builtin:test/noclass.yaml:9:14: error: unknown event class 'ChekReturn'\n"
            "  hint: did you mean 'CheckReturn'?\n");
}

TEST(Validation, EventOfTheWrongDirection) {
  EXPECT_EQ(messages("direction.yaml",
                     with_line(5, "  - {name: start, start: true, outputs: [ProxyPathCompleted]}")),
            "builtin:test/direction.yaml:5:42: error: 'ProxyPathCompleted' is an input event; "
            "places send output events\n");
  EXPECT_EQ(messages("direction2.yaml", with_line(9, "    inputs: [ProxyExecutePath]")),
            "builtin:test/direction2.yaml:9:14: error: 'ProxyExecutePath' is an output event; "
            "transitions wait for input events\n");
}

TEST(Validation, FieldConstantOfTheWrongType) {
  EXPECT_EQ(messages("fieldtype.yaml", with_line(6,
                                                 "  - {name: end, end: true, outputs: [{event: "
                                                 "StartTimer, fields: {duration_s: soon}}]}")),
            "builtin:test/fieldtype.yaml:6:79: error: field 'duration_s' of StartTimer must be a "
            "number, got 'soon'\n");
}

TEST(Validation, FieldVariableOfTheWrongType) {
  const std::string text =
      with_line(3, "variables: {spot: {type: point}}",
                with_line(6,
                          "  - {name: end, end: true, outputs: [{event: AllocationRequest, "
                          "fields: {locations: $spot}}]}"));
  EXPECT_EQ(messages("fieldvar.yaml", text),
            "builtin:test/fieldvar.yaml:6:85: error: field 'locations' of AllocationRequest has "
            "type points but variable 'spot' has type point\n");
}

TEST(Validation, WrittenVariableOfTheWrongType) {
  const std::string text =
      with_line(3, "variables: {spot: {type: point}}",
                with_line(9,
                          "    inputs: [{event: OperatorCreatedLocations, writes: {locations: "
                          "spot}}]"));
  EXPECT_EQ(messages("writes.yaml", text),
            "builtin:test/writes.yaml:9:68: error: field 'locations' of OperatorCreatedLocations "
            "has type points but variable 'spot' has type point\n");
}

TEST(Validation, UnknownField) {
  EXPECT_EQ(messages("nofield.yaml", with_line(6,
                                               "  - {name: end, end: true, outputs: [{event: "
                                               "StartTimer, fields: {duration: 3}}]}")),
            "builtin:test/nofield.yaml:6:67: error: StartTimer has no field 'duration'\n"
            "  hint: did you mean 'duration_s'?\n");
}

TEST(Validation, BadRequirements) {
  EXPECT_THAT(messages("req.yaml", with_line(10, "    from: {start: \">= one G\"}")),
              HasSubstr("builtin:test/req.yaml:10:19: error: 'one' is not a token count\n"
                        "  hint: incoming requirements are absent C, >= N C, < N C, all RT or "
                        "none; C is G, P, T, any, RT, SMT or task:NAME\n"));
  EXPECT_THAT(messages("req2.yaml", with_line(10, "    from: {start: take all RT}")),
              HasSubstr("builtin:test/req2.yaml:10:19: error: 'take all RT' is an outgoing "
                        "requirement; incoming edges only guard\n"));
  EXPECT_THAT(messages("req3.yaml", with_line(11, "    to: {end: \">= 1 G\"}")),
              HasSubstr("builtin:test/req3.yaml:11:15: error: '>= 1 G' is an incoming "
                        "requirement; outgoing edges move tokens\n"));
}

TEST(Validation, RelevantTokensWithoutInputEvents) {
  EXPECT_EQ(messages("rt.yaml",
                     with_line(9, "    inputs: []", with_line(11, "    to: {end: take all RT}"))),
            "builtin:test/rt.yaml:8:5: error: transition 'go' uses relevant tokens (RT) but has "
            "no input events to name them\n");
}

TEST(Validation, SubMissionTokensWithoutSubMission) {
  EXPECT_EQ(messages("smt.yaml", with_line(11, "    to: {end: take all SMT}")),
            "builtin:test/smt.yaml:8:5: error: transition 'go' uses sub-mission tokens (SMT) but "
            "none of its input places has a sub-mission\n");
}

TEST(Validation, MissingSubMissionFile) {
  EXPECT_EQ(
      messages("nosub.yaml",
               with_line(5, "  - {name: start, start: true, submissions: [missing.yaml]}")),
      "builtin:test/nosub.yaml:5:46: error: cannot read plan file 'builtin:test/missing.yaml'\n");
}

TEST(Validation, IncludeCycle) {
  testing::add_builtin_file(
      "cycle_b.yaml", with_line(5, "  - {name: start, start: true, submissions: [cycle_a.yaml]}"));
  EXPECT_EQ(messages("cycle_a.yaml",
                     with_line(5, "  - {name: start, start: true, submissions: [cycle_b.yaml]}")),
            "builtin:test/cycle_b.yaml:5:46: error: sub-mission 'builtin:test/cycle_a.yaml' "
            "includes itself (cycle: builtin:test/cycle_a.yaml -> builtin:test/cycle_b.yaml -> "
            "builtin:test/cycle_a.yaml)\n");
}

TEST(Validation, InheritedVariableMissingOrMistypedInParent) {
  testing::add_builtin_file(
      "child_inherits.yaml",
      with_line(3, "variables: {paths: {type: proxy_paths, scope: inherited}}"));
  const std::string include =
      with_line(5, "  - {name: start, start: true, submissions: [child_inherits.yaml]}");
  EXPECT_EQ(messages("parent_lacks.yaml", include),
            "builtin:test/parent_lacks.yaml:5:46: error: sub-mission 'child_inherits.yaml' "
            "inherits variable 'paths' but plan 'v' has no such variable\n");
  EXPECT_EQ(
      messages("parent_wrong.yaml", with_line(3, "variables: {paths: {type: points}}", include)),
      "builtin:test/parent_wrong.yaml:5:46: error: sub-mission 'child_inherits.yaml' "
      "inherits variable 'paths' as proxy_paths but plan 'v' declares it points\n");
}

TEST(Validation, UnknownTask) {
  EXPECT_EQ(messages("notask.yaml", with_line(3, "tasks: [north]",
                                              with_line(11, "    to: {end: take 1 task:nroth}"))),
            "builtin:test/notask.yaml:11:15: error: unknown task 'nroth'\n"
            "  hint: did you mean 'north'?\n");
}

TEST(Validation, VariableDeclarations) {
  EXPECT_EQ(messages("vartype.yaml", with_line(3, "variables: {a: {type: pointz}}")),
            "builtin:test/vartype.yaml:3:23: error: unknown variable type 'pointz'\n"
            "  hint: did you mean 'point'?\n");
  EXPECT_EQ(messages("varscope.yaml", with_line(3, "variables: {a: {type: point, scope: world}}")),
            "builtin:test/varscope.yaml:3:37: error: scope of variable 'a': unknown variable "
            "scope 'world'\n"
            "  hint: one of: local, inherited, global\n");
  EXPECT_EQ(
      messages("varproxies.yaml", with_line(3, "variables: {a: {type: proxies, initial: [b0]}}")),
      "builtin:test/varproxies.yaml:3:41: error: initial value of variable 'a' has type "
      "proxies, which only exists at run time and cannot be a constant\n"
      "  hint: use a variable ($name) written by an input event\n");
}

TEST(Validation, GlobalVariableWithTwoTypes) {
  testing::add_builtin_file("global_b.yaml",
                            with_line(3, "variables: {home: {type: points, scope: global}}"));
  const std::string text =
      with_line(3, "variables: {home: {type: point, scope: global}}",
                with_line(6, "  - {name: end, end: true, submissions: [global_b.yaml]}"));
  EXPECT_EQ(messages("global_a.yaml", text),
            "builtin:test/global_b.yaml:3:13: error: global variable 'home' has type points here "
            "but point at builtin:test/global_a.yaml:3\n");
}

TEST(Validation, BadMarkup) {
  EXPECT_EQ(messages("markup.yaml",
                     with_line(9, "    inputs: [{event: CheckReturn, markup: {trigger: later}}]")),
            "builtin:test/markup.yaml:9:53: error: markup.trigger: unknown trigger 'later'\n"
            "  hint: did you mean 'never'?\n");
  EXPECT_EQ(
      messages("markup2.yaml",
               with_line(9, "    inputs: [{event: CheckReturn, markup: {trigger: timeout}}]")),
      "builtin:test/markup2.yaml:9:43: error: markup trigger 'timeout' needs timeout_s > 0\n");
}

TEST(Validation, WarningsUnreachableAndNoPathToAnEnd) {
  EXPECT_EQ(messages("warn_unreachable.yaml",
                     with_line(6, "  - {name: end, end: true}\n  - {name: island}")),
            std::string("builtin:test/warn_unreachable.yaml:7:5: warning: place 'island' is "
                        "unreachable from the start place 'start'\n"
                        "builtin:test/warn_unreachable.yaml:7:5: warning: place 'island' has no "
                        "path to an end place or an abort") +
                kNoPathHint);
}

TEST(Validation, WarningBatteryCriticalHandling) {
  EXPECT_EQ(messages("warn_battery.yaml", with_line(5,
                                                    "  - {name: start, start: true, outputs: "
                                                    "[{event: ProxyGotoPoint, fields: {point: "
                                                    "[1, 2]}}]}")),
            "builtin:test/warn_battery.yaml:5:5: warning: boats can be in place 'start' "
            "(ProxyGotoPoint) without any BatteryCritical handling\n"
            "  hint: add a transition on BatteryCritical or a proxy interrupt "
            "(ProxyInterruptReceived), or `suppress: [no_battery_handling]`\n");
  EXPECT_EQ(messages("warn_suppressed.yaml",
                     with_line(5,
                               "  - {name: start, start: true, suppress: [no_battery_handling], "
                               "outputs: [{event: ProxyGotoPoint, fields: {point: [1, 2]}}]}")),
            "");
  EXPECT_EQ(messages("warn_handled.yaml",
                     with_line(5,
                               "  - {name: start, start: true, outputs: [{event: ProxyGotoPoint, "
                               "fields: {point: [1, 2]}}]}",
                               with_line(9, "    inputs: [BatteryCritical]"))),
            "");
  EXPECT_EQ(messages("warn_bad_id.yaml",
                     with_line(5, "  - {name: start, start: true, suppress: [battery]}")),
            "builtin:test/warn_bad_id.yaml:5:43: error: unknown warning id 'battery'\n"
            "  hint: one of: unreachable, no_end_path, no_battery_handling, unrequested_reply\n");
}

TEST(Validation, RepositoryPlansAreClean) {
  // Every plan in plans/ loads with no error and no warning (issue 4: "all must validate clean").
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(test_support::source_dir() + "/plans")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 10u);
  for (const std::string& file : files) {
    DiagnosticSink sink;
    auto lib = load_plan(test_support::source_dir() + "/plans/" + file, testing::catalogue(), sink);
    EXPECT_TRUE(lib) << file;
    EXPECT_EQ(testing::diagnostics_text(sink), "") << file;
  }
}

TEST(Validation, LoadOrThrowCarriesEveryMessage) {
  try {
    load_plan_or_throw(testing::add_builtin_file("throw.yaml", with_line(5, "  - {name: start}")),
                       testing::catalogue());
    FAIL() << "expected LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()),
              "builtin:test/throw.yaml:1:1: error: plan 'v' has no start place\n"
              "  hint: mark exactly one place with `start: true`");
  }
}

}  // namespace
}  // namespace flotilla::spn

namespace flotilla::spn {
namespace {

// The annotated example of docs/plan-format.md is a valid plan (loaded as if it were in plans/).
TEST(Validation, DocumentationExampleIsValid) {
  const std::string doc_path = test_support::source_dir() + "/docs/plan-format.md";
  auto doc = read_file(doc_path);
  ASSERT_TRUE(doc) << doc_path;
  const std::size_t begin = doc->find("```yaml\n");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = doc->find("```\n", begin + 8);
  ASSERT_NE(end, std::string::npos);
  DiagnosticSink sink;
  auto lib = load_plan_text(doc->substr(begin + 8, end - begin - 8),
                            test_support::source_dir() + "/plans/doc_example.yaml",
                            testing::catalogue(), sink);
  EXPECT_TRUE(lib);
  EXPECT_EQ(testing::diagnostics_text(sink), "");
}

}  // namespace
}  // namespace flotilla::spn

// P/T nets of the Model Checking Contest (../shared/data/pnml): the PNML importer and the
// reachability analysis must give the contest's reference answers. Skips when ../shared is missing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "engine/core/file_io.h"
#include "engine/spn/pt_net.h"
#include "tests/support/source_paths.h"

namespace flotilla::spn {
namespace {

// ../shared/data/pnml (FLOTILLA_SHARED_DIR in the environment overrides ../shared).
const std::string kDir = test_support::shared_path("data/pnml");

std::optional<PtNet> load(const std::string& model) {
  const std::string path = kDir + "/" + model + "/model.pnml";
  auto text = read_file(path);
  if (!text) return std::nullopt;
  DiagnosticSink sink;
  auto net = import_pnml(*text, path, sink);
  for (const Diagnostic& d : sink.diagnostics()) ADD_FAILURE() << d.format();
  return net;
}

TEST(Pnml, ReferenceAnswersOfTheModelCheckingContest) {
  auto csv = read_file(kDir + "/expected.csv");
  if (!csv) GTEST_SKIP() << kDir << "/expected.csv is missing (no ../shared): skipping";
  std::stringstream in(*csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = test_support::split_csv_line(line);
  auto col = [&](const std::vector<std::string>& row, const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return row.at(i);
    }
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  auto flag = [](bool b) { return std::string(b ? "TRUE" : "FALSE"); };
  int checked = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto row = test_support::split_csv_line(line);
    const std::string& model = row.at(0);
    SCOPED_TRACE(model);
    auto net = load(model);
    ASSERT_TRUE(net);
    EXPECT_EQ(std::to_string(net->places.size()), col(row, "places"));
    EXPECT_EQ(std::to_string(net->transitions.size()), col(row, "transitions"));
    const PtAnalysis a = analyse(*net);
    ASSERT_TRUE(a.complete);
    EXPECT_EQ(std::to_string(a.states), col(row, "STATES"));
    EXPECT_EQ(std::to_string(a.edges), col(row, "RG_EDGES"));
    EXPECT_EQ(std::to_string(a.max_tokens_in_place), col(row, "MAX_TOKEN_IN_PLACE"));
    EXPECT_EQ(std::to_string(a.max_tokens_per_marking), col(row, "MAX_TOKEN_PER_MARKING"));
    EXPECT_EQ(flag(a.deadlock), col(row, "ReachabilityDeadlock"));
    EXPECT_EQ(flag(a.live), col(row, "Liveness"));
    EXPECT_EQ(flag(a.one_safe), col(row, "OneSafe"));
    EXPECT_EQ(flag(a.quasi_live), col(row, "QuasiLiveness"));
    EXPECT_EQ(flag(a.stable_marking), col(row, "StableMarking"));
    ++checked;
  }
  EXPECT_EQ(checked, 11);
}

TEST(Pnml, EveryModelImports) {
  if (!std::filesystem::is_directory(kDir)) GTEST_SKIP() << kDir << " is missing: skipping";
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    if (!entry.is_directory()) continue;
    SCOPED_TRACE(entry.path().filename().string());
    auto net = load(entry.path().filename().string());
    ASSERT_TRUE(net);
    EXPECT_FALSE(net->places.empty());
    EXPECT_FALSE(net->transitions.empty());
    ++n;
  }
  EXPECT_EQ(n, 21);
}

TEST(Pnml, PhilosophersStateCountFollowsTheClosedForm) {
  // N dining philosophers in this model have 3^N reachable markings (5: 243, as the contest says).
  if (!std::filesystem::is_directory(kDir)) GTEST_SKIP() << kDir << " is missing: skipping";
  auto net = load("Philosophers-PT-000010");
  ASSERT_TRUE(net);
  const PtAnalysis a = analyse(*net);
  EXPECT_EQ(a.states, 59049u);
  EXPECT_TRUE(a.deadlock);
}

TEST(Pnml, ErrorsHaveFileLineAndColumn) {
  DiagnosticSink sink;
  EXPECT_FALSE(
      import_pnml("<pnml>\n  <net type='x/ptnet'>\n  <place id='p'>\n</pnml>", "t.pnml", sink));
  ASSERT_EQ(sink.diagnostics().size(), 1u);
  EXPECT_EQ(sink.diagnostics()[0].format(), "t.pnml:4:1: error: expected </place>, found </pnml>");
  DiagnosticSink sink2;
  EXPECT_FALSE(
      import_pnml("<pnml><net type=\"http://x/ptnet\">\n<place id=\"p\"/><transition id=\"t\"/>"
                  "\n<arc id=\"a\" source=\"p\" target=\"q\"/></net></pnml>",
                  "u.pnml", sink2));
  ASSERT_EQ(sink2.diagnostics().size(), 1u);
  EXPECT_EQ(sink2.diagnostics()[0].format(),
            "u.pnml:3:1: error: arc from 'p' to 'q' does not join a place and a transition");
  DiagnosticSink sink3;
  EXPECT_FALSE(import_pnml("<pnml><net type='colored'/></pnml>", "v.pnml", sink3));
  EXPECT_EQ(sink3.diagnostics().at(0).format(),
            "v.pnml:1:7: error: net type 'colored' is not a P/T net: only P/T nets (type ...ptnet) "
            "can be imported (coloured nets cannot)");
}

TEST(Pnml, ReadArcsAndWeights) {
  // t reads p (pre 1, post 1) and moves 2 tokens from a to b: a=4 -> two firings, then deadlock.
  DiagnosticSink sink;
  auto net = import_pnml(R"(<?xml version="1.0"?>
<pnml><!-- c --><net id="n" type ="http://www.pnml.org/version-2009/grammar/ptnet"><page id="g">
<place id="p"><initialMarking><text>1</text></initialMarking></place>
<place id="a"><initialMarking><text>4</text></initialMarking></place>
<place id="b"/>
<transition id="t"><graphics><position x="1" y="2"/></graphics></transition>
<arc id="1" source="p" target="t"/><arc id="2" source="t" target="p"/>
<arc id="3" source="a" target="t"><inscription><text>2</text></inscription></arc>
<arc id="4" source="t" target="b"><inscription><text>2</text></inscription></arc>
</page></net></pnml>)",
                         "w.pnml", sink);
  ASSERT_TRUE(net) << (sink.diagnostics().empty() ? "" : sink.diagnostics()[0].format());
  const PtAnalysis a = analyse(*net);
  EXPECT_EQ(a.states, 3u);
  EXPECT_EQ(a.edges, 2u);
  EXPECT_TRUE(a.deadlock);
  EXPECT_EQ(a.max_tokens_in_place, 4);
  EXPECT_TRUE(a.stable_marking);  // p keeps its one token
  EXPECT_FALSE(a.live);
}

}  // namespace
}  // namespace flotilla::spn

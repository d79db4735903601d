// PNML export of plans that fit P/T nets: the exported document is read back by engine/spn's PNML
// importer into the same net (round trip), and plans that do not fit are located errors.
#include "engine/verify/pnml_export.h"

#include <gtest/gtest.h>

#include "tests/verify/verify_test_util.h"

namespace flotilla::verify::testing {
namespace {

bool same_arcs(const std::vector<spn::PtArc>& a, const std::vector<spn::PtArc>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].place != b[i].place || a[i].weight != b[i].weight) return false;
  }
  return true;
}

TEST(PnmlExport, GenericPlanRoundTrips) {
  auto lib = load("tests/verify/data/generic_counter.yaml");
  ASSERT_TRUE(lib);
  DiagnosticSink sink;
  const auto net = plan_as_pt_net(*lib, sink);
  ASSERT_TRUE(net) << (sink.diagnostics().empty() ? "" : sink.diagnostics()[0].format());
  // idle -(1)-> start_jobs -(2)-> running -(1)-> finish_job -(1)-> finished -(2)-> all_done -(2)->
  // end
  ASSERT_EQ(net->places, (std::vector<std::string>{"p_idle", "p_running", "p_finished", "p_end"}));
  EXPECT_EQ(net->initial, (std::vector<int>{1, 0, 0, 0}));
  ASSERT_EQ(net->transitions.size(), 3u);
  EXPECT_TRUE(same_arcs(net->transitions[0].pre, {{0, 1}}));
  EXPECT_TRUE(same_arcs(net->transitions[0].post, {{1, 2}}));
  EXPECT_TRUE(same_arcs(net->transitions[2].pre, {{2, 2}}));
  EXPECT_TRUE(same_arcs(net->transitions[2].post, {{3, 2}}));

  const std::string pnml = to_pnml(*net);
  DiagnosticSink back_sink;
  const auto back = spn::import_pnml(pnml, "export.pnml", back_sink);
  ASSERT_TRUE(back) << pnml;
  EXPECT_EQ(back->places, net->places);
  EXPECT_EQ(back->initial, net->initial);
  ASSERT_EQ(back->transitions.size(), net->transitions.size());
  for (std::size_t t = 0; t < net->transitions.size(); ++t) {
    EXPECT_EQ(back->transitions[t].id, net->transitions[t].id);
    EXPECT_TRUE(same_arcs(back->transitions[t].pre, net->transitions[t].pre)) << t;
    EXPECT_TRUE(same_arcs(back->transitions[t].post, net->transitions[t].post)) << t;
  }
  // The exported net's token game: 1 -> start -> 2 running -> ... -> end with 2 tokens.
  const spn::PtAnalysis a = spn::analyse(*back);
  EXPECT_TRUE(a.complete);
  EXPECT_EQ(a.states, 5u);  // idle, 2 running, 1+1, 2 finished, end(2)
  EXPECT_TRUE(a.deadlock);  // the end marking enables nothing
}

TEST(PnmlExport, ReadArcGivesBackWhatTheFiringDoesNotMove) {
  auto lib = load("tests/verify/data/generic_counter.yaml");
  ASSERT_TRUE(lib);
  DiagnosticSink sink;
  const auto net = plan_as_pt_net(*lib, sink);
  ASSERT_TRUE(net);
  // finish_job: `>= 1 G` on running, take 1 G to finished: nothing given back.
  EXPECT_TRUE(same_arcs(net->transitions[1].pre, {{1, 1}}));
  EXPECT_TRUE(same_arcs(net->transitions[1].post, {{2, 1}}));
}

TEST(PnmlExport, PlanWithBoatsDoesNotFitAndSaysWhere) {
  auto lib = load("plans/clv_standard.yaml");
  ASSERT_TRUE(lib);
  DiagnosticSink sink;
  EXPECT_FALSE(plan_as_pt_net(*lib, sink));
  ASSERT_FALSE(sink.diagnostics().empty());
  EXPECT_EQ(
      sink.diagnostics()[0].format().substr(0, repo_path("plans/clv_standard.yaml").size() + 6),
      repo_path("plans/clv_standard.yaml") + ":49:12");
}

TEST(PnmlExport, SubMissionDoesNotFit) {
  auto lib = load("plans/clv_interrupts.yaml");
  ASSERT_TRUE(lib);
  DiagnosticSink sink;
  EXPECT_FALSE(plan_as_pt_net(*lib, sink));
  std::string all;
  for (const Diagnostic& d : sink.diagnostics()) all += d.format() + "\n";
  EXPECT_NE(all.find("place 'assemble' starts a sub-mission; the plan does not fit a P/T net"),
            std::string::npos)
      << all;
}

}  // namespace
}  // namespace flotilla::verify::testing

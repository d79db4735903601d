// Counterexample files: written by the verifier, read back into the same steps, replayed on a fresh
// runtime to the reported marking; bad files are `path:line:col: error:` diagnostics.
#include "engine/verify/trace_file.h"

#include <gtest/gtest.h>

#include "tests/verify/verify_test_util.h"

namespace flotilla::verify::testing {
namespace {

std::string messages(const DiagnosticSink& sink) {
  std::string s;
  for (const Diagnostic& d : sink.diagnostics()) s += d.format() + "\n";
  return s;
}

TEST(TraceFile, CounterexampleRoundTripsAndReplaysToItsMarking) {
  // clv_standard without its terminal declaration: the run into `stranded` is a counterexample.
  const Verified v = verify_plan("tests/verify/data/stranded_undeclared.yaml", 2);
  const PropertyResult& e = v.get("effective");
  ASSERT_EQ(e.verdict, Verdict::kFails);
  const Counterexample cx = counterexample_of(v.space, e);
  TraceFile tf;
  tf.boats = 2;
  tf.plan = "tests/verify/data/stranded_undeclared.yaml";
  tf.property = e.name;
  tf.steps = cx.steps;
  tf.marking = cx.marking;
  const std::string text = write_trace(*v.space.library, tf);
  DiagnosticSink sink;
  const auto back = read_trace(text, "cx.json", *v.space.library, sink);
  ASSERT_TRUE(back) << messages(sink) << text;
  EXPECT_EQ(back->steps, cx.steps);
  EXPECT_EQ(back->marking, cx.marking);
  const ReplayResult r = replay_trace(v.space.library, *back);
  EXPECT_TRUE(r.matches) << text;
  EXPECT_NE(r.records_jsonl.find("ran_flat"), std::string::npos);
}

TEST(TraceFile, TimerStepsRoundTrip) {
  VerifyOptions o;
  o.boats = 1;
  o.without_events = {"ProxyPathFailed"};
  const StateSpace space = explore(load("tests/verify/data/interrupt_lost.yaml"), o);
  const VerifyReport report = check_properties(space);
  const Counterexample cx = counterexample_of(space, *report.find("interrupts_resumable"));
  TraceFile tf;
  tf.boats = 1;
  tf.steps = cx.steps;
  tf.marking = cx.marking;
  DiagnosticSink sink;
  const auto back = read_trace(write_trace(*space.library, tf), "t.json", *space.library, sink);
  ASSERT_TRUE(back) << messages(sink);
  EXPECT_EQ(back->steps, cx.steps);
  EXPECT_TRUE(replay_trace(space.library, *back).matches);
}

TEST(TraceFile, ErrorsAreLocated) {
  auto lib = load("plans/clv_standard.yaml");
  ASSERT_TRUE(lib);
  DiagnosticSink sink;
  const auto t = read_trace(
      "{\"flotilla_counterexample\": 1, \"boats\": 1, \"steps\": [\n"
      "  {\"event\": \"NoSuchEvent\"},\n"
      "  {\"event\": \"ProxyInterruptReceived\", \"fields\": {\"name\": 3, \"colour\": \"x\"}}]}\n",
      "bad.json", *lib, sink);
  EXPECT_FALSE(t);
  const std::string m = messages(sink);
  EXPECT_NE(m.find("bad.json:2:13: error: step.event: 'NoSuchEvent' is not an input event class"),
            std::string::npos)
      << m;
  EXPECT_NE(
      m.find("bad.json:3:61: error: step.fields: ProxyInterruptReceived has no field 'colour'"),
      std::string::npos)
      << m;
}

TEST(TraceFile, UnsupportedVersionIsAnError) {
  auto lib = load("plans/clv_standard.yaml");
  ASSERT_TRUE(lib);
  DiagnosticSink sink;
  EXPECT_FALSE(read_trace("{\"flotilla_counterexample\": 2, \"steps\": []}", "v.json", *lib, sink));
  EXPECT_NE(messages(sink).find("v.json:1:29: error: flotilla_counterexample: version 2 is not "
                                "supported"),
            std::string::npos)
      << messages(sink);
}

}  // namespace
}  // namespace flotilla::verify::testing

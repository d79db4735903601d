// Issue 4, test 6: the same scenario and seed give the same summary and a byte-identical trace.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "engine/mission/mission_summary.h"
#include "engine/sim/run_summary.h"
#include "engine/sim/trace_writer.h"
#include "tests/mission/mission_test_util.h"
#include "tests/support/temp_dir.h"

namespace flotilla::mission {
namespace {

using testing::data_path;

struct Outcome {
  std::string summary;
  std::string trace;
  std::uint64_t hash = 0;
};

Outcome run_once(const std::filesystem::path& trace_path, std::uint64_t seed) {
  RunOverrides o;
  o.seed = seed;
  ScenarioRun run(data_path("lake_incidents.yaml"), o);
  auto trace = std::make_unique<sim::TraceWriter>(trace_path.string(), run.simulation());
  sim::EventCounter counter;
  run.add_observer(trace.get());
  run.add_observer(&counter);
  const std::string reason = run.run_to_end();
  trace->finish(run.simulation(), reason);
  trace.reset();  // closed: everything is on disk
  Outcome out;
  out.summary = add_mission_summary(
      sim::summary_json(sim::summarize(run.simulation(), 0.0, reason, counter.counts())),
      run.mission()->stats());
  std::ifstream in(trace_path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  out.trace = ss.str();
  out.hash = run.simulation().state_hash();
  return out;
}

TEST(MissionDeterminism, SameSeedSameSummaryAndTrace) {
  const test_support::TempDir dir("flotilla-mission-det");
  const Outcome a = run_once(dir.file("a.trace"), 11);
  const Outcome b = run_once(dir.file("b.trace"), 11);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.summary, b.summary);
  ASSERT_FALSE(a.trace.empty());
  EXPECT_TRUE(a.trace == b.trace) << "traces differ";
  EXPECT_NE(a.trace.find("\"type\":\"mission\""), std::string::npos);
  EXPECT_NE(a.trace.find("trigger_interrupt:manned_boat"), std::string::npos);
  // Another seed: other locations, another run.
  const Outcome c = run_once(dir.file("c.trace"), 12);
  EXPECT_NE(a.summary, c.summary);
}

}  // namespace
}  // namespace flotilla::mission

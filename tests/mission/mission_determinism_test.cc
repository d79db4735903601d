// Issue 4, test 6: the same scenario and seed give the same summary and a byte-identical trace.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "engine/session/run_session.h"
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
  session::RunSettings settings;
  settings.scenario = data_path("lake_incidents.yaml");
  settings.overrides.seed = seed;
  settings.trace_path = trace_path.string();
  session::RunSession session(settings);
  nlohmann::ordered_json summary = session.run().summary;
  summary.erase("wall_time_s");  // the only figures that are not the run's
  summary.erase("real_time_factor");
  Outcome out;
  out.summary = summary.dump(2);
  std::ifstream in(trace_path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  out.trace = ss.str();
  out.hash = session.simulation().state_hash();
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

// Golden hashes of whole runs: for a full-fidelity run, a planar run and a mission run, the hash
// of the final state (Simulation::state_hash: bodies, wind and its RNG, batteries, controllers,
// the plan runtimes) and of the trace they write are compared with tests/golden/hashes/<case>.txt.
// A change of behaviour, however small, fails here with both hashes printed. When the change is
// intended, rewrite the stored values and commit them with the change:
//   FLOTILLA_UPDATE_GOLDEN=1 ctest --test-dir build/ci -R GoldenRun
// (the render goldens, tests/render/golden/, update with the same variable). The values are the
// same in the ci (RelWithDebInfo, -O2) and Debug (-O0, as the asan preset) builds (checked): no
// -ffast-math, and the default x86-64 target has no FMA instructions to contract into, so the
// optimisation level does not change a result. A -march=native build may differ.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>

#include "engine/core/file_io.h"
#include "engine/core/state_hasher.h"
#include "engine/mission/scenario_run.h"
#include "engine/sim/trace_writer.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::mission {
namespace {

const std::string kSource = test_support::source_dir();

struct GoldenRunCase {
  const char* name;      // tests/golden/hashes/<name>.txt
  const char* scenario;  // relative to the source tree
  world::Fidelity fidelity;
  double duration_s;
};

// gtest prints a failing case by its name.
void PrintTo(const GoldenRunCase& c, std::ostream* os) {  // NOLINT(readability-identifier-naming)
  *os << c.name;
}

struct RunHashes {
  std::uint64_t state = 0;
  std::uint64_t trace = 0;
};

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// The trace with the source folder written as "$SRC", so that the hash does not depend on where
// the tree is checked out (the header names the scenario and model files by their paths).
std::string without_source_dir(std::string text) {
  for (std::size_t at = text.find(kSource); at != std::string::npos; at = text.find(kSource, at)) {
    text.replace(at, kSource.size(), "$SRC");
  }
  return text;
}

RunHashes run_case(const GoldenRunCase& c) {
  RunOverrides o;
  o.fidelity = c.fidelity;
  o.duration_s = c.duration_s;
  ScenarioRun run(kSource + "/" + c.scenario, o);
  const test_support::TempDir dir("flotilla-golden");
  const std::string path = dir.file("run.trace");
  {
    sim::TraceWriter trace(path, run.simulation());
    run.add_observer(&trace);
    const std::string reason = run.run_to_end().text();
    trace.finish(run.simulation(), reason);
    // Each case runs to its duration (a run cut short would hash less than it should).
    EXPECT_EQ(reason, "duration") << c.name;
    EXPECT_DOUBLE_EQ(run.simulation().time_s(), c.duration_s) << c.name;
  }
  RunHashes h;
  h.state = run.simulation().state_hash();
  StateHasher t;
  t.add_text(without_source_dir(read_file(path).value_or("")));
  h.trace = t.value();
  return h;
}

std::string golden_path(const GoldenRunCase& c) {
  return kSource + "/tests/golden/hashes/" + c.name + ".txt";
}

// Reads "state <hex>" and "trace <hex>" lines (other lines are comments).
bool read_golden(const std::string& path, RunHashes& out) {
  const auto text = read_file(path);
  if (!text) return false;
  bool state = false, trace = false;
  std::size_t pos = 0;
  while (pos < text->size()) {
    std::size_t end = text->find('\n', pos);
    if (end == std::string::npos) end = text->size();
    const std::string line = text->substr(pos, end - pos);
    pos = end + 1;
    if (line.starts_with("state ")) {
      out.state = std::stoull(line.substr(6), nullptr, 16);
      state = true;
    } else if (line.starts_with("trace ")) {
      out.trace = std::stoull(line.substr(6), nullptr, 16);
      trace = true;
    }
  }
  return state && trace;
}

void write_golden(const std::string& path, const GoldenRunCase& c, const RunHashes& h) {
  std::ofstream out(path, std::ios::binary);
  out << "# Golden hashes of tests/golden/run_hash_test.cc, case " << c.name << ": " << c.scenario
      << ", " << (c.fidelity == world::Fidelity::kFull ? "full" : "planar") << ", " << c.duration_s
      << " s.\n"
      << "# Rewritten by FLOTILLA_UPDATE_GOLDEN=1 (see the test); commit it with the change.\n"
      << "state " << hex(h.state) << "\ntrace " << hex(h.trace) << "\n";
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

class GoldenRun : public ::testing::TestWithParam<GoldenRunCase> {};

TEST_P(GoldenRun, FinalStateAndTraceHashesMatchTheStoredOnes) {
  const GoldenRunCase& c = GetParam();
  const RunHashes actual = run_case(c);
  const std::string path = golden_path(c);
  if (std::getenv("FLOTILLA_UPDATE_GOLDEN") != nullptr) {
    write_golden(path, c, actual);
    GTEST_SKIP() << "wrote " << path;
  }
  RunHashes expected;
  ASSERT_TRUE(read_golden(path, expected))
      << path << " is missing or has no 'state'/'trace' line; actual: state " << hex(actual.state)
      << ", trace " << hex(actual.trace) << " (FLOTILLA_UPDATE_GOLDEN=1 writes it)";
  EXPECT_TRUE(actual.state == expected.state && actual.trace == expected.trace)
      << c.name << ": the run changed.\n"
      << "  state hash: expected " << hex(expected.state) << ", actual " << hex(actual.state)
      << "\n  trace hash: expected " << hex(expected.trace) << ", actual " << hex(actual.trace)
      << "\nIf the change is intended: FLOTILLA_UPDATE_GOLDEN=1 ctest -R GoldenRun, and commit "
      << path;
}

INSTANTIATE_TEST_SUITE_P(
    ShortRuns, GoldenRun,
    ::testing::Values(
        GoldenRunCase{"full_lake_windy", "worlds/lake_windy.yaml", world::Fidelity::kFull, 15.0},
        GoldenRunCase{"planar_lake_windy", "worlds/lake_windy.yaml", world::Fidelity::kPlanar,
                      60.0},
        GoldenRunCase{"mission_lake_incidents", "tests/mission/data/lake_incidents.yaml",
                      world::Fidelity::kPlanar, 150.0}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

// The mission layer's plan runtimes are part of the run's state hash (MissionRun::append_state):
// an event queued in the root plan's runtime changes it, though no body has moved.
TEST(RunStateHash, CoversTheMissionPlanRuntimes) {
  ScenarioRun run(kSource + "/tests/mission/data/lake_incidents.yaml");
  for (int i = 0; i < 100; ++i) run.step();
  const std::uint64_t before = run.simulation().state_hash();
  EXPECT_EQ(run.simulation().state_hash(), before);
  spn::InputEvent abort;
  abort.class_name = "AbortMissionReceived";
  run.mission()->post(kMainRun, abort);
  EXPECT_NE(run.simulation().state_hash(), before);
}

}  // namespace
}  // namespace flotilla::mission

// `flotilla run` end to end: the default scenario, outputs, errors with file:line:col, exit codes,
// Ctrl-C keeping what was recorded, determinism from the command line.
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "engine/core/file_io.h"
#include "engine/sim/trace_reader.h"
#include "tests/support/cli.h"
#include "tests/support/source_paths.h"

namespace flotilla {
namespace {

using test_support::CliResult;

class Cli : public ::testing::Test {
 protected:
  // Runs the flotilla binary with `args` (a shell-quoted string) in the temporary folder.
  CliResult run_cli(const std::string& args) const {
    return test_support::run_flotilla(args, dir_);
  }
  std::string path(const std::string& name) const { return dir_.file(name); }
  void write(const std::string& name, const std::string& text) const { dir_.write(name, text); }
  test_support::TempDir dir_{"flotilla-cli"};
};

TEST_F(Cli, DefaultScenarioRunsAndWritesEveryOutput) {
  const CliResult r = run_cli("run --duration 30 --trace '" + path("run.trace") + "' --csv '" +
                              path("run.csv") + "' --summary '" + path("summary.json") + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("scenario clv_lake"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mission clv_interrupts (interrupt): not completed"), std::string::npos)
      << r.out;
  const auto j = nlohmann::json::parse(read_file(path("summary.json")).value());
  EXPECT_DOUBLE_EQ(j.at("sim_time_s").get<double>(), 30.0);
  EXPECT_GT(j.at("real_time_factor").get<double>(), 0.0);
  EXPECT_EQ(j.at("steps").get<int>(), 30 * 240);
  ASSERT_EQ(j.at("boats").size(), 3u);
  EXPECT_GT(j.at("boats").at(0).at("distance_m").get<double>(), 10.0);
  const sim::Trace t = sim::read_trace(path("run.trace"));
  EXPECT_EQ(t.samples.size(), 301u);
  ASSERT_TRUE(t.end.has_value());
  EXPECT_EQ(t.end->reason, "duration");
  const std::string csv = read_file(path("run.csv")).value();
  EXPECT_TRUE(csv.starts_with("time_s,boat,x_m,y_m,z_m,"));
}

// The default scenario is the thesis' CLV mission with interrupts: run to its end, its summary
// holds the mission's figures (issue 4).
TEST_F(Cli, DefaultMissionCompletesWithItsFigures) {
  const CliResult r = run_cli("run -q --summary '" + path("summary.json") + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(path("summary.json")).value());
  EXPECT_EQ(j.at("end_reason"), "plan_completed");
  const auto& m = j.at("mission");
  EXPECT_EQ(m.at("plan"), "clv_interrupts");
  EXPECT_EQ(m.at("execution"), "interrupt");
  EXPECT_TRUE(m.at("plan_completed").get<bool>());
  // The run stops at the end of the tick in which the plan completed.
  EXPECT_NEAR(m.at("completion_time_s").get<double>(), j.at("sim_time_s").get<double>(), 0.01);
  EXPECT_EQ(m.at("locations").get<int>(), 20);
  EXPECT_EQ(m.at("locations_visited").get<int>(), 20);
  EXPECT_EQ(m.at("alarms").get<int>(), 1);
  EXPECT_GE(m.at("recharges").get<int>(), 1);
  int clicks = 0;
  for (const auto& [action, n] : m.at("clicks_by_action").items()) clicks += n.get<int>();
  EXPECT_EQ(clicks, m.at("operator_clicks").get<int>());
  EXPECT_EQ(m.at("clicks_by_action").at("create_locations").get<int>(), 21);  // 20 points + OK
  int visited = 0;
  ASSERT_EQ(m.at("boats").size(), 3u);
  for (const auto& b : m.at("boats")) {
    visited += b.at("locations_visited").get<int>();
    EXPECT_GE(b.at("idle_s").get<double>(), 0.0);
  }
  EXPECT_EQ(visited, 20);
  EXPECT_EQ(m.at("final_marking").at("end"), "P:alpha P:bravo P:charlie");
}

TEST_F(Cli, MalformedScenarioIsAFileLineColumnError) {
  write("bad.yaml",
        "format: flotilla-scenario/1\n"
        "name: bad\n"
        "wrold: {}\n");
  const CliResult r = run_cli("run '" + path("bad.yaml") + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(path("bad.yaml") + ":3:1: error: unknown key 'wrold'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("flotilla: error: cannot load scenario"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(Cli, MissingScenarioFile) {
  const CliResult r = run_cli("run '" + path("nope.yaml") + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(path("nope.yaml") + ": error: cannot read scenario file"), std::string::npos)
      << r.err;
}

TEST_F(Cli, MissionErrorIsAFileLineColumnError) {
  write("m.yaml",
        "format: flotilla-scenario/1\n"
        "include: " +
            test_support::source_dir() +
            "/worlds/clv_lake.yaml\n"
            "mission:\n"
            "  execution: sometimes\n");
  const CliResult r = run_cli("run '" + path("m.yaml") + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(path("m.yaml") +
                       ":4:14: error: mission.execution: unknown execution model 'sometimes'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(Cli, BadOptionValues) {
  EXPECT_NE(run_cli("run --fidelity medium").code, 0);
  const CliResult r = run_cli("run --duration -5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--duration must be positive"), std::string::npos) << r.err;
  const CliResult w = run_cli("run --duration 1 --trace /nonexistent-dir/x.trace");
  EXPECT_EQ(w.code, 2);
  EXPECT_NE(w.err.find("cannot write trace file '/nonexistent-dir/x.trace'"), std::string::npos)
      << w.err;
}

TEST_F(Cli, SameSeedSameTraceBytesDifferentSeedDifferent) {
  ASSERT_EQ(
      run_cli("run -q --duration 20 --fidelity planar --seed 5 --trace '" + path("a.trace") + "'")
          .code,
      0);
  ASSERT_EQ(
      run_cli("run -q --duration 20 --fidelity planar --seed 5 --trace '" + path("b.trace") + "'")
          .code,
      0);
  ASSERT_EQ(
      run_cli("run -q --duration 20 --fidelity planar --seed 6 --trace '" + path("c.trace") + "'")
          .code,
      0);
  const std::string a = read_file(path("a.trace")).value();
  EXPECT_EQ(a, read_file(path("b.trace")).value());
  EXPECT_NE(a, read_file(path("c.trace")).value());
}

TEST_F(Cli, CtrlCKeepsTheTraceAndSummary) {
  const std::string trace = path("long.trace"), summary = path("long.json");
  // Interrupted as Ctrl-C would, once the run has recorded a few samples.
  ASSERT_EQ(test_support::interrupt_flotilla(
                {"run", "--duration", "100000", "--trace", trace, "--summary", summary},
                test_support::file_reaches(trace, 20000), std::chrono::milliseconds(200 * 25)),
            130);
  const sim::Trace t = sim::read_trace(trace);
  ASSERT_TRUE(t.end.has_value());
  EXPECT_EQ(t.end->reason, "interrupted");
  EXPECT_GT(t.samples.size(), 2u);
  const auto j = nlohmann::json::parse(read_file(summary).value());
  EXPECT_EQ(j.at("end_reason").get<std::string>(), "interrupted");
  EXPECT_NEAR(j.at("sim_time_s").get<double>(), t.end->time_s, 1e-9);
}

TEST_F(Cli, HelpListsTheCommands) {
  const CliResult r = run_cli("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* cmd : {"run", "plan"}) EXPECT_NE(r.out.find(cmd), std::string::npos) << cmd;
  EXPECT_EQ(run_cli("run --help").code, 0);
}

}  // namespace
}  // namespace flotilla

// Command-line and input errors of `flotilla` as a new user meets them (issue 9): every bad option
// is one line and exit 2, every out-of-range time, rate, count or grid size in a scenario is a
// located error and exit 2, and --help / --version still exit 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "tests/support/cli.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla {
namespace {

using test_support::CliResult;
using Result = CliResult;

class CliErrors : public ::testing::Test {
 protected:
  // Runs the flotilla binary with `args` (a shell-quoted string), capturing stdout and stderr.
  Result cli(const std::string& args) const { return test_support::run_flotilla(args, dir_); }
  std::string path(const std::string& name) const { return dir_.file(name); }
  void write(const std::string& name, const std::string& text) const { dir_.write(name, text); }
  // A one-boat scenario on a square lake; `extra` follows the boats (line 5 on).
  std::string scenario(const std::string& extra) const {
    return "format: flotilla-scenario/1\n"
           "world: {water: [[0, 0], [100, 0], [100, 100], [0, 100]]}\n"
           "boats:\n"
           "  - {name: a, model: " +
           test_support::source_dir() + "/models/airboat/airboat.urdf, position: [50, 50]}\n" +
           extra;
  }

  test_support::TempDir dir_{"flotilla-cli-errors"};
};

// Exit 2 and exactly one line on stderr, with nothing on stdout.
void expect_one_line_error(const Result& r, const std::string& line) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "flotilla: error: " + line + "\n");
  EXPECT_EQ(r.out, "");
}

TEST_F(CliErrors, NegativeSeedIsRejected) {
  expect_one_line_error(cli("run --seed -5"),
                        "--seed must be a whole number from 0 to 18446744073709551615, got '-5' "
                        "(see --help)");
}

TEST_F(CliErrors, SeedThatIsNotANumberExitsTwo) {
  expect_one_line_error(cli("run --seed abc"),
                        "--seed must be a whole number from 0 to 18446744073709551615, got 'abc' "
                        "(see --help)");
}

TEST_F(CliErrors, SeedAboveTwoToTheSixtyFourIsRejected) {
  expect_one_line_error(cli("render --seed 18446744073709551616 -o x.png"),
                        "--seed must be a whole number from 0 to 18446744073709551615, got "
                        "'18446744073709551616' (see --help)");
}

TEST_F(CliErrors, HugeDurationIsRejectedNotRunForZeroSteps) {
  expect_one_line_error(cli("run --duration 1e300"),
                        "--duration must be at most 1e+07 s (about 115 days), got 1e+300 "
                        "(see --help)");
  expect_one_line_error(cli("render --duration 1e300 -o x.png"),
                        "--duration must be at most 1e+07 s (about 115 days), got 1e+300 "
                        "(see --help)");
}

TEST_F(CliErrors, DurationThatIsNotANumber) {
  expect_one_line_error(cli("run --duration soon"),
                        "--duration must be a number of seconds, got 'soon' (see --help)");
}

TEST_F(CliErrors, UnknownOptionAndMissingValueExitTwoWithOneLine) {
  const Result unknown = cli("run --bogus");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_EQ(std::count(unknown.err.begin(), unknown.err.end(), '\n'), 1) << unknown.err;
  EXPECT_NE(unknown.err.find("flotilla: error: "), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("--bogus"), std::string::npos) << unknown.err;
  const Result missing = cli("run --seed");
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  const Result fidelity = cli("run --fidelity medium");
  EXPECT_EQ(fidelity.code, 2);
  EXPECT_EQ(std::count(fidelity.err.begin(), fidelity.err.end(), '\n'), 1) << fidelity.err;
  const Result none = cli("");
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(std::count(none.err.begin(), none.err.end(), '\n'), 1) << none.err;
}

TEST_F(CliErrors, HelpAndVersionStillExitZero) {
  const Result help = cli("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("run"), std::string::npos);
  EXPECT_EQ(cli("run --help").code, 0);
  const Result version = cli("--version");
  EXPECT_EQ(version.code, 0);
  EXPECT_NE(version.out.find("flotilla"), std::string::npos);
}

TEST_F(CliErrors, ScenarioDurationAboveTheLimitIsALocatedError) {
  write("s.yaml", scenario("sim: {duration_s: 1e300}\n"));
  const Result r = cli("run -q '" + path("s.yaml") + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(
      r.err.find(path("s.yaml") + ":5:19: error: sim.duration_s must be <= 1e+07, got 1e+300"),
      std::string::npos)
      << r.err;
}

TEST_F(CliErrors, TinyDtIsALocatedError) {
  write("s.yaml", scenario("sim: {dt_s: 1e-300}\n"));
  const Result r = cli("run -q '" + path("s.yaml") + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(path("s.yaml") + ":5:13: error: sim.dt_s must be >= 1e-05, got 1e-300"),
            std::string::npos)
      << r.err;
}

TEST_F(CliErrors, CommandAtAHugeTimeIsALocatedError) {
  write("s.yaml", scenario("commands:\n  - {boat: a, time_s: 1e300, stop: true}\n"));
  const Result r = cli("run -q '" + path("s.yaml") + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(
      r.err.find(path("s.yaml") + ":6:23: error: commands[0].time_s must be <= 1e+07, got 1e+300"),
      std::string::npos)
      << r.err;
}

TEST_F(CliErrors, DiagonalCurrentGridIsALocatedErrorNotABadAlloc) {
  std::string csv = "x_m,y_m,u_mps,v_mps\n";
  for (int i = 0; i < 50000; ++i) csv += std::to_string(i) + "," + std::to_string(i) + ",0,0\n";
  write("diag.csv", csv);
  write("s.yaml",
        "format: flotilla-scenario/1\n"
        "world:\n"
        "  water: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"
        "  current: {type: grid, file: diag.csv}\n"
        "boats:\n"
        "  - {name: a, model: " +
            test_support::source_dir() + "/models/airboat/airboat.urdf, position: [50, 50]}\n");
  const Result r = cli("run -q '" + path("s.yaml") + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(path("diag.csv") +
                       ":1:1: error: the grid spans 50000 x 50000 = 2500000000 samples"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace flotilla

// The upper (and lower) bounds of every time, rate and count of a scenario (docs/world-format.md,
// "Limits"): each out-of-range value is a located error with its exact text, never a silent
// 0-step run or an overflowing conversion (issue 9).
#include <gtest/gtest.h>

#include "engine/world/scenario_loader.h"
#include "tests/world/scenario_test_util.h"

namespace flotilla::world {
namespace {

using testing::kOneBoat;
using testing::load_errors;
using testing::square_world;
using testing::TempDir;

class LimitsError : public ::testing::Test {
 protected:
  std::string at(int line, int col) const { return testing::error_at(dir_, line, col); }
  // `sim:` on line 6 (after one boat on lines 4-5).
  std::string sim_errors(const std::string& sim) const {
    return load_errors(dir_, square_world() + kOneBoat + sim);
  }
  // One command per line from line 7.
  std::string command_errors(const std::string& commands) const {
    return load_errors(dir_, square_world() + kOneBoat + "commands:\n" + commands);
  }
  TempDir dir_;
};

TEST_F(LimitsError, DurationAboveTheLongestRun) {
  EXPECT_EQ(sim_errors("sim: {duration_s: 1e300}\n"),
            at(6, 19) +
                "sim.duration_s must be <= 1e+07, got 1e+300\n"
                "  hint: runs are at most 1e+07 s (about 115 days) long");
}

TEST_F(LimitsError, DurationAtTheLimitLoads) {
  EXPECT_EQ(sim_errors("sim: {duration_s: 1e7}\n"), "");
}

TEST_F(LimitsError, TinyDt) {
  EXPECT_EQ(sim_errors("sim: {dt_s: 1e-300}\n"),
            at(6, 13) +
                "sim.dt_s must be >= 1e-05, got 1e-300\n"
                "  hint: the physics step is at least 1e-05 s (100 kHz)");
}

TEST_F(LimitsError, HugeDtAsAFraction) {
  EXPECT_EQ(sim_errors("sim: {dt_s: 3/1}\n"),
            at(6, 13) +
                "sim.dt_s must be <= 1, got 3\n"
                "  hint: the physics step is at most 1 s; planar fidelity uses 1/40 s");
}

TEST_F(LimitsError, TinyControlRate) {
  EXPECT_EQ(sim_errors("sim: {control_rate_hz: 1e-300}\n"),
            at(6, 24) +
                "sim.control_rate_hz must be >= 0.001, got 1e-300\n"
                "  hint: rates are at least 0.001 Hz (one sample per 1000 s)");
}

TEST_F(LimitsError, HugeRecordRate) {
  EXPECT_EQ(sim_errors("sim: {record_rate_hz: 1e300}\n"),
            at(6, 23) +
                "sim.record_rate_hz must be <= 100000, got 1e+300\n"
                "  hint: rates are at most 100 kHz");
}

TEST_F(LimitsError, SeedAboveInt64IsNotAnInteger) {
  EXPECT_EQ(sim_errors("sim: {seed: 99999999999999999999}\n"),
            at(6, 13) + "sim.seed must be an integer, got '99999999999999999999'");
}

TEST_F(LimitsError, CommandAfterTheLongestRun) {
  EXPECT_EQ(command_errors("  - {boat: a, time_s: 1e300, stop: true}\n"),
            at(7, 23) +
                "commands[0].time_s must be <= 1e+07, got 1e+300\n"
                "  hint: runs are at most 1e+07 s (about 115 days) long");
}

TEST_F(LimitsError, CurrentPeriodAboveTheLongestRun) {
  EXPECT_EQ(load_errors(dir_, square_world("  current: {type: uniform, velocity_mps: [1, 0],"
                                           " variation: {amplitude: 0.2, period_s: 1e300}}\n") +
                                  kOneBoat),
            at(4, 88) +
                "world.current.variation.period_s must be <= 1e+07, got 1e+300\n"
                "  hint: runs are at most 1e+07 s (about 115 days) long");
}

TEST_F(LimitsError, WindTimeConstantAboveTheLongestRun) {
  EXPECT_EQ(load_errors(dir_, square_world("  wind: {gust_time_constant_s: 2e7}\n") + kOneBoat),
            at(4, 32) +
                "world.wind.gust_time_constant_s must be <= 1e+07, got 2e+07\n"
                "  hint: runs are at most 1e+07 s (about 115 days) long");
}

TEST_F(LimitsError, UnknownBoatOfACommandListsTheBoats) {
  EXPECT_EQ(command_errors("  - {boat: zulu, stop: true}\n"),
            at(7, 12) + "unknown boat 'zulu'\n  hint: one of: a");
}

}  // namespace
}  // namespace flotilla::world

// One test per error of the boats, sim and commands sections, with its exact text, file, line and
// column (issue 2, test 10).
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/world/scenario_loader.h"
#include "tests/world/scenario_test_util.h"

namespace flotilla::world {
namespace {

using testing::kOneBoat;
using testing::load_errors;
using testing::square_world;
using testing::TempDir;

// Line 1-3: format and the square lake (0..100 m), with an island 'rock' on line 4.
const std::string kWorld =
    square_world("  islands: [{name: rock, polygon: [[40, 80], [60, 80], [60, 90], [40, 90]]}]\n");

class ScenarioError : public ::testing::Test {
 protected:
  std::string at(int line, int col) const { return testing::error_at(dir_, line, col); }
  // Boats on lines 5.., starting at line 6.
  std::string boats_errors(const std::string& boats) const {
    return load_errors(dir_, kWorld + "boats:\n" + boats);
  }
  // `sim:` on line 7 (after one boat on lines 5-6).
  std::string sim_errors(const std::string& sim) const {
    return load_errors(dir_, kWorld + kOneBoat + sim);
  }
  // One command per line from line 8 (boat 'a' on lines 5-6, `commands:` on line 7).
  std::string command_errors(const std::string& commands) const {
    return load_errors(dir_, kWorld + kOneBoat + "commands:\n" + commands);
  }
  TempDir dir_;
};

TEST_F(ScenarioError, MissingBoats) {
  EXPECT_EQ(load_errors(dir_, kWorld), at(1, 1) + "scenario is missing the key 'boats'");
}

TEST_F(ScenarioError, EmptyBoats) {
  EXPECT_EQ(load_errors(dir_, kWorld + "boats: []\n"),
            at(5, 8) + "the scenario has no boats\n  hint: add at least one entry to boats:");
}

TEST_F(ScenarioError, BoatsNotAList) {
  EXPECT_EQ(load_errors(dir_, kWorld + "boats: {name: a}\n"),
            at(5, 8) + "boats must be a list, got a mapping");
}

TEST_F(ScenarioError, BoatUnknownKey) {
  EXPECT_EQ(boats_errors("  - {name: a, model: boat.urdf, position: [50, 50], battery: 0.5}\n"),
            at(6, 53) +
                "unknown key 'battery' in boats[0]\n"
                "  hint: allowed keys: battery_fraction, model, name, position, yaw_deg, "
                "yaw_rad");
}

TEST_F(ScenarioError, BoatMissingModel) {
  EXPECT_EQ(boats_errors("  - {name: a, position: [50, 50]}\n"),
            at(6, 5) + "boats[0] is missing the key 'model'");
}

TEST_F(ScenarioError, ModelFileNotFound) {
  EXPECT_EQ(boats_errors("  - {name: a, model: ../models/none.urdf, position: [50, 50]}\n"),
            at(6, 22) + "model file '../models/none.urdf' not found\n  hint: resolved to '" +
                std::filesystem::path(dir_.path()).parent_path().string() +
                "/models/none.urdf'; paths are relative to the file that names them");
}

TEST_F(ScenarioError, BoatOutsideTheWater) {
  EXPECT_EQ(boats_errors("  - {name: a, model: boat.urdf, position: [50, 120]}\n"),
            at(6, 43) +
                "boat 'a' starts on land: (50, 120) is outside the water area\n"
                "  hint: move it onto the water; the nearest shore is 20 m away");
}

TEST_F(ScenarioError, BoatOnAnIsland) {
  EXPECT_EQ(boats_errors("  - {name: a, model: boat.urdf, position: [50, 84]}\n"),
            at(6, 43) +
                "boat 'a' starts on land: (50, 84) is inside island 'rock'\n"
                "  hint: move it onto the water; the nearest shore is 4 m away");
}

TEST_F(ScenarioError, BoatPositionWrongType) {
  EXPECT_EQ(boats_errors("  - {name: a, model: boat.urdf, position: here}\n"),
            at(6, 43) + "boats[0].position must be a list of 2 numbers, got 'here'");
}

TEST_F(ScenarioError, DuplicateBoatName) {
  EXPECT_EQ(boats_errors("  - {name: a, model: boat.urdf, position: [50, 50]}\n"
                         "  - {name: a, model: boat.urdf, position: [20, 20]}\n"),
            at(7, 5) +
                "duplicate name 'a': already used by the boat 'a'\n"
                "  hint: first defined at " +
                dir_.file("s.yaml") + ":6:5; boat names must be unique");
}

TEST_F(ScenarioError, BatteryFractionAboveOne) {
  EXPECT_EQ(
      boats_errors("  - {name: a, model: boat.urdf, position: [50, 50], battery_fraction: 1.5}\n"),
      at(6, 71) +
          "boats[0].battery_fraction must be in [0, 1], got 1.5\n"
          "  hint: the initial charge as a fraction of the battery's capacity");
}

TEST_F(ScenarioError, BatteryFractionNegative) {
  EXPECT_EQ(
      boats_errors("  - {name: a, model: boat.urdf, position: [50, 50], battery_fraction: -0.1}\n"),
      at(6, 71) +
          "boats[0].battery_fraction must be in [0, 1], got -0.1\n"
          "  hint: the initial charge as a fraction of the battery's capacity");
}

TEST_F(ScenarioError, YawGivenTwice) {
  EXPECT_EQ(
      boats_errors("  - {name: a, model: boat.urdf, position: [50, 50], yaw_deg: 9, yaw_rad: 1}\n"),
      at(6, 74) + "give either yaw_deg or yaw_rad, not both");
}

TEST_F(ScenarioError, UnknownFidelity) {
  EXPECT_EQ(sim_errors("sim: {fidelity: plannar}\n"),
            at(7, 17) + "sim.fidelity: unknown fidelity 'plannar'\n  hint: did you mean 'planar'?");
}

TEST_F(ScenarioError, UnknownGuidance) {
  EXPECT_EQ(sim_errors("sim: {guidance: velocity}\n"),
            at(7, 17) +
                "sim.guidance: unknown guidance 'velocity'\n"
                "  hint: one of: velocity_vector, pivot_turns");
}

TEST_F(ScenarioError, NonPositiveDt) {
  EXPECT_EQ(sim_errors("sim: {dt_s: 0}\n"), at(7, 13) + "sim.dt_s must be > 0, got 0");
}

TEST_F(ScenarioError, NegativeFractionDt) {
  EXPECT_EQ(sim_errors("sim: {dt_s: -1/240}\n"),
            at(7, 13) + "sim.dt_s must be > 0, got -0.00416667");
}

TEST_F(ScenarioError, DtNotANumber) {
  EXPECT_EQ(sim_errors("sim: {dt_s: fast}\n"), at(7, 13) + "sim.dt_s must be a number, got 'fast'");
}

TEST_F(ScenarioError, NonPositiveDuration) {
  EXPECT_EQ(sim_errors("sim: {duration_s: -5}\n"),
            at(7, 19) + "sim.duration_s must be > 0, got -5");
}

TEST_F(ScenarioError, NonPositiveControlRate) {
  EXPECT_EQ(sim_errors("sim: {control_rate_hz: 0}\n"),
            at(7, 24) + "sim.control_rate_hz must be > 0, got 0");
}

TEST_F(ScenarioError, NonPositiveRecordRate) {
  EXPECT_EQ(sim_errors("sim: {record_rate_hz: -1}\n"),
            at(7, 23) + "sim.record_rate_hz must be > 0, got -1");
}

TEST_F(ScenarioError, NegativeSeed) {
  EXPECT_EQ(sim_errors("sim: {seed: -3}\n"), at(7, 13) + "sim.seed must be >= 0, got -3");
}

TEST_F(ScenarioError, SeedNotAnInteger) {
  EXPECT_EQ(sim_errors("sim: {seed: 1.5}\n"), at(7, 13) + "sim.seed must be an integer, got '1.5'");
}

TEST_F(ScenarioError, StopWhenIdleNotABoolean) {
  EXPECT_EQ(sim_errors("sim: {stop_when_idle: maybe}\n"),
            at(7, 23) + "sim.stop_when_idle must be true or false, got 'maybe'");
}

TEST_F(ScenarioError, SimNotAMapping) {
  EXPECT_EQ(sim_errors("sim: fast\n"), at(7, 6) + "sim must be a mapping (key: value), got 'fast'");
}

TEST_F(ScenarioError, UnknownSimKey) {
  EXPECT_EQ(sim_errors("sim: {duration: 5}\n"),
            at(7, 7) + "unknown key 'duration' in sim\n  hint: did you mean 'duration_s'?");
}

TEST_F(ScenarioError, CommandForAnUnknownBoat) {
  EXPECT_EQ(command_errors("  - {boat: b, stop: true}\n"),
            at(8, 12) + "unknown boat 'b'\n  hint: did you mean 'a'?");
}

TEST_F(ScenarioError, CommandWithoutBoat) {
  EXPECT_EQ(command_errors("  - {stop: true}\n"),
            at(8, 5) + "commands[0] is missing the key 'boat'");
}

TEST_F(ScenarioError, CommandAtNegativeTime) {
  EXPECT_EQ(command_errors("  - {time_s: -1, boat: a, stop: true}\n"),
            at(8, 14) + "commands[0].time_s must be >= 0, got -1");
}

TEST_F(ScenarioError, CommandWithoutAction) {
  EXPECT_EQ(command_errors("  - {boat: a, speed_mps: 1}\n"),
            at(8, 5) +
                "commands[0] has no action\n"
                "  hint: give exactly one of goto, path, station_keep or stop");
}

TEST_F(ScenarioError, CommandWithTwoActions) {
  EXPECT_EQ(command_errors("  - {boat: a, goto: [10, 10], stop: true}\n"),
            at(8, 37) +
                "commands[0] has more than one action\n"
                "  hint: give exactly one of goto, path, station_keep or stop");
}

TEST_F(ScenarioError, GotoWithSeveralPoints) {
  EXPECT_EQ(command_errors("  - {boat: a, goto: [[10, 10], [20, 20]]}\n"),
            at(8, 21) +
                "commands[0].goto takes one point, got a list of 2 points\n"
                "  hint: use path: for several waypoints");
}

TEST_F(ScenarioError, StationKeepWithSeveralPoints) {
  EXPECT_EQ(command_errors("  - {boat: a, station_keep: [[10, 10], [20, 20]]}\n"),
            at(8, 29) +
                "commands[0].station_keep takes one point, got a list of 2 points\n"
                "  hint: give one [x, y] or name");
}

TEST_F(ScenarioError, PathWithoutPoints) {
  EXPECT_EQ(command_errors("  - {boat: a, path: []}\n"),
            at(8, 21) + "commands[0].path needs at least 1 point, got 0");
}

TEST_F(ScenarioError, PathWithASinglePointNotInAList) {
  EXPECT_EQ(command_errors("  - {boat: a, path: [10, 10]}\n"),
            at(8, 21) +
                "commands[0].path must be a list of points, got a single point\n"
                "  hint: write path: [[x1, y1], [x2, y2], ...] or use goto: for one point");
}

TEST_F(ScenarioError, PathPointWithOneCoordinate) {
  EXPECT_EQ(command_errors("  - {boat: a, path: [[10, 10], [20]]}\n"),
            at(8, 32) + "commands[0].path[1] must be a list of 2 numbers, got a list of 1");
}

TEST_F(ScenarioError, NegativeSpeed) {
  EXPECT_EQ(command_errors("  - {boat: a, goto: [10, 10], speed_mps: -1}\n"),
            at(8, 42) + "commands[0].speed_mps must be > 0, got -1");
}

TEST_F(ScenarioError, NegativeRadius) {
  EXPECT_EQ(command_errors("  - {boat: a, station_keep: [10, 10], radius_m: -2}\n"),
            at(8, 49) + "commands[0].radius_m must be > 0, got -2");
}

TEST_F(ScenarioError, StopFalse) {
  EXPECT_EQ(command_errors("  - {boat: a, stop: false}\n"),
            at(8, 21) + "commands[0].stop must be true (or leave the command out)");
}

TEST_F(ScenarioError, HoldOnStop) {
  EXPECT_EQ(command_errors("  - {boat: a, stop: true, hold: true}\n"),
            at(8, 33) +
                "commands[0].hold is for goto and path\n"
                "  hint: a boat told to station_keep holds already; one told to stop drifts");
}

TEST_F(ScenarioError, HoldNotABool) {
  EXPECT_EQ(command_errors("  - {boat: a, goto: [10, 10], hold: 3}\n"),
            at(8, 37) + "commands[0].hold must be true or false, got '3'");
}

TEST_F(ScenarioError, UnknownPointName) {
  EXPECT_EQ(load_errors(dir_, square_world("  locations: [[10, 10], [20, 20]]\n") + kOneBoat +
                                  "commands:\n  - {boat: a, path: [L1, L3]}\n"),
            at(8, 26) + "unknown point 'L3' in commands[0].path[1]\n  hint: did you mean 'L1'?");
}

TEST_F(ScenarioError, CommandPointOnLand) {
  EXPECT_EQ(command_errors("  - {boat: a, goto: [50, 85]}\n"),
            at(8, 21) +
                "commands[0].goto (50, 85) is on land: inside island 'rock'\n"
                "  hint: a boat can never reach it; the nearest shore is 5 m away");
}

TEST_F(ScenarioError, CommandsNotAList) {
  EXPECT_EQ(load_errors(dir_, kWorld + kOneBoat + "commands: {boat: a}\n"),
            at(7, 11) + "commands must be a list, got a mapping");
}

TEST(ScenarioWarning, BoatsStartingOnTopOfEachOther) {
  TempDir dir;
  EXPECT_EQ(testing::load_warnings(
                dir, square_world() + "boats:\n"
                                      "  - {name: a, model: boat.urdf, position: [50, 50]}\n"
                                      "  - {name: b, model: boat.urdf, position: [50, 50.5]}\n"),
            dir.file("s.yaml") +
                ":6:5: warning: boats 'a' and 'b' start 0.5 m apart and will collide at once");
}

TEST(ScenarioWarning, CoarseFullFidelityStepAndTwoCommandsAtOnce) {
  TempDir dir;
  EXPECT_EQ(testing::load_warnings(dir, square_world() + kOneBoat +
                                            "sim: {dt_s: 0.05}\n"
                                            "commands:\n"
                                            "  - {boat: a, goto: [10, 10]}\n"
                                            "  - {boat: a, stop: true}\n"),
            dir.file("s.yaml") +
                ":6:13: warning: sim.dt_s 0.05 s is coarse for full fidelity\n"
                "  hint: the 6-DOF hull wants about 1/240 s; use fidelity: planar "
                "for large steps\n" +
                dir.file("s.yaml") +
                ":9:5: warning: boat 'a' gets two commands at 0 s; this later one replaces it");
}

}  // namespace
}  // namespace flotilla::world

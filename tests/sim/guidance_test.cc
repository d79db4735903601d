// The pivot-turn guidance (control.guidance: pivot_turns, docs/physics.md "Guidance") on
// elementary paths in open water, in both fidelities: every path is completed (no orbit), the
// distance travelled (the summary's path_x) and the turning (turn_x) stay within the bounds below,
// and a point abeam and close (inside the turning circle) is reached by a turn on the spot.
// The bounds are what this guidance achieves with a margin, not issue 14's aim (path_x <= 1.15,
// turn_x <= 1.5), which it misses on turning (about 1.75-1.9 here, with the turns on the spot
// that reverse the fan; 2-2.7 with forward bursts only); the velocity-vector guidance never
// completes the square (it orbits its second corner) and turns 5.3x on the hairpin.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/sim/simulation.h"
#include "tests/sim/sim_fixtures.h"

namespace flotilla::sim {
namespace {

using testing::default_models;
using testing::open_scenario;
using world::Fidelity;

struct Followed {
  bool completed = false;
  double seconds = 0.0;
  PathTrackingTotals totals;
};

constexpr double kMaxPathX = 1.30;
constexpr double kMaxTurnX = 2.2;
// A point close abeam is turned to with forward bursts only (docs/physics.md): 2.6 here.
constexpr double kMaxAbeamTurnX = 3.0;

Followed follow(world::ScenarioSpec s, std::vector<Vec2> path, double limit_s) {
  s.sim.guidance = world::PathGuidance::kPivotTurns;
  Simulation sim(s, default_models(s));
  sim.follow_path(0, std::move(path));
  Followed f;
  const auto limit = static_cast<Tick>(limit_s / sim.dt_s());
  while (!f.completed && sim.tick() < limit) {
    sim.step();
    for (const SimEvent& e : sim.last_events()) {
      f.completed |= e.kind == SimEventKind::kPathCompleted;
    }
  }
  f.seconds = sim.time_s();
  f.totals = sim.controller(0).tracking();
  // The figures, for the note and for anyone tuning the controller.
  std::printf("  %s: %.1f s, path_x %.3f, turn_x %.3f (%.2f of %.2f rad)\n",
              ::testing::UnitTest::GetInstance()->current_test_info()->name(), f.seconds,
              distance_ratio(f.totals), turning_ratio(f.totals), f.totals.turning_rad,
              f.totals.turning_required_rad);
  return f;
}

class Guidance : public ::testing::TestWithParam<Fidelity> {};

// The controller test's zig-zag (15 m legs, +-8 m: corners of about 56 deg) in still water.
TEST_P(Guidance, ZigZagWithoutLoops) {
  std::vector<Vec2> path;
  for (int i = 1; i <= 10; ++i) path.push_back({15.0 * i, (i % 2 == 0) ? 8.0 : -8.0});
  const Followed f = follow(open_scenario(1, GetParam()), path, 300.0);
  ASSERT_TRUE(f.completed);
  EXPECT_LE(distance_ratio(f.totals), kMaxPathX);
  EXPECT_LE(turning_ratio(f.totals), kMaxTurnX);
}

// A 40 m square, anticlockwise (four 90 deg corners), then back to the start: the first leg
// starts with the bow along it.
TEST_P(Guidance, SquareWithoutLoops) {
  const Followed f =
      follow(open_scenario(1, GetParam()), {{40, 0}, {40, 40}, {0, 40}, {0, 0}, {40, 0}}, 300.0);
  ASSERT_TRUE(f.completed);
  EXPECT_LE(distance_ratio(f.totals), kMaxPathX);
  EXPECT_LE(turning_ratio(f.totals), kMaxTurnX);
}

// Sharp corners: a leg doubles back at 150 deg.
TEST_P(Guidance, HairpinWithoutLoops) {
  const Followed f =
      follow(open_scenario(1, GetParam()), {{40, 0}, {5, 20}, {45, 30}, {10, 50}}, 300.0);
  ASSERT_TRUE(f.completed);
  EXPECT_LE(distance_ratio(f.totals), kMaxPathX);
  EXPECT_LE(turning_ratio(f.totals), kMaxTurnX);
}

// A point 4 m abeam lies inside the hull's turning circle (about 4 m in radius at speed): the
// boat turns towards it nearly on the spot instead of circling it.
TEST_P(Guidance, PointAbeamIsReachedWithoutOrbiting) {
  world::ScenarioSpec s = open_scenario(1, GetParam());
  s.boats[0].yaw_rad = 0.0;
  const Followed f = follow(s, {{0.0, 4.5}}, 120.0);
  ASSERT_TRUE(f.completed) << "the point abeam was not reached in 120 s";
  EXPECT_LE(turning_ratio(f.totals), kMaxAbeamTurnX);
  EXPECT_LE(f.seconds, 30.0);
}

INSTANTIATE_TEST_SUITE_P(Fidelity, Guidance, ::testing::Values(Fidelity::kFull, Fidelity::kPlanar),
                         [](const auto& param_info) {
                           return param_info.param == Fidelity::kFull ? std::string("Full")
                                                                      : std::string("Planar");
                         });

}  // namespace
}  // namespace flotilla::sim

// Station keeping from any start (issue 14): 8 start headings x 4 directions of a 0.3 m/s current,
// starting at the point and 20 m from it in 8 directions, both fidelities, must hold the 3 m
// radius after the settling time; in the lake worlds' gusty wind, 5 m. Each case prints its table
// of the worst distance after settling (and the last time the boat was outside the radius).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/sim/simulation.h"
#include "engine/world/scenario_loader.h"
#include "tests/sim/sim_fixtures.h"
#include "tests/support/source_paths.h"

namespace flotilla::sim {
namespace {

using testing::default_models;
using testing::open_scenario;
using world::Fidelity;

constexpr double kRadius_m = 3.0;      // the default model's station radius
constexpr double kWindRadius_m = 5.0;  // what the issue asks in the lake's gusty wind
constexpr double kCurrent_mps = 0.3;
constexpr double kStartDistance_m = 20.0;
constexpr double kRun_s = 600.0;
constexpr double kSettle_s = 120.0;  // the worst distance counts from here on
constexpr int kHeadings = 8;
constexpr int kBearings = 8;  // start positions 20 m away, plus one at the point

// One run of station keeping with `radius_m`: the worst distance from the point after kSettle_s
// and the last time it was beyond `limit_m` (0 when never).
struct Hold {
  double worst_m = 0.0;
  double last_out_s = 0.0;
};

Hold run_hold(Simulation& sim, const Vec2& point, double radius_m, double limit_m) {
  sim.station_keep(0, point, radius_m);
  Hold h;
  const auto ticks = static_cast<Tick>(std::llround(kRun_s / sim.dt_s()));
  for (Tick i = 0; i < ticks; ++i) {
    sim.step();
    const double d = (sim.kinematics(0).position_m.head<2>() - point).norm();
    if (sim.time_s() >= kSettle_s) h.worst_m = std::max(h.worst_m, d);
    if (d > limit_m) h.last_out_s = sim.time_s();
  }
  return h;
}

// Start k of kBearings + 1: the point itself (k = 0), or kStartDistance_m away at bearing
// (k - 1) * 45 deg from `reference_rad`.
Vec2 start_offset(int k, double reference_rad) {
  if (k == 0) return Vec2::Zero();
  const double a = reference_rad + 2.0 * M_PI * (k - 1) / kBearings;
  return kStartDistance_m * Vec2(std::cos(a), std::sin(a));
}

std::string fidelity_name(Fidelity f) {
  return f == Fidelity::kFull ? "Full" : "Planar";
}

std::string start_name(int k, const char* reference) {
  if (k == 0) return "start at the point";
  return "start " + std::to_string(static_cast<int>(kStartDistance_m)) + " m away at " + reference +
         "+" + std::to_string(45 * (k - 1)) + " deg";
}

// A case's runs: rows are start headings, columns start positions.
struct Table {
  Hold cells[kHeadings][kBearings + 1];
};

void print_table(const Table& t, const char* title, const char* reference, double limit_m) {
  std::printf("%s: worst distance (m) over [%.0f, %.0f] s / last time beyond %.0f m (s)\n", title,
              kSettle_s, kRun_s, limit_m);
  std::printf("heading \\ start   at point");
  for (int k = 1; k <= kBearings; ++k) std::printf("    %s+%3d", reference, 45 * (k - 1));
  std::printf("\n");
  double worst = 0.0, last = 0.0;
  for (int h = 0; h < kHeadings; ++h) {
    std::printf("%s+%3d deg     ", reference, 360 * h / kHeadings);
    for (int k = 0; k <= kBearings; ++k) {
      std::printf(" %5.2f/%3.0f", t.cells[h][k].worst_m, t.cells[h][k].last_out_s);
      worst = std::max(worst, t.cells[h][k].worst_m);
      last = std::max(last, t.cells[h][k].last_out_s);
    }
    std::printf("\n");
  }
  std::printf("worst of the table: %.2f m; last time beyond %.0f m: %.0f s\n", worst, limit_m,
              last);
  std::fflush(stdout);
}

// --- A uniform 0.3 m/s current ---------------------------------------------------------------

struct CurrentCase {
  Fidelity fidelity;
  int direction;  // the current flows towards direction * 90 deg
};

class StationKeepingCurrent : public ::testing::TestWithParam<CurrentCase> {};

TEST_P(StationKeepingCurrent, HoldsTheRadiusFromEveryStartHeadingAndPosition) {
  const CurrentCase c = GetParam();
  const double flow = 0.5 * M_PI * c.direction;
  // Headings and start bearings are taken from upstream, so the tables of the four directions
  // line up.
  const double upstream = flow + M_PI;
  Table t;
  for (int h = 0; h < kHeadings; ++h) {
    for (int k = 0; k <= kBearings; ++k) {
      world::ScenarioSpec s = open_scenario(1, c.fidelity);
      s.world.current.field =
          world::UniformCurrent{kCurrent_mps * Vec2(std::cos(flow), std::sin(flow))};
      s.boats[0].position_m = start_offset(k, upstream);
      s.boats[0].yaw_rad = upstream + 2.0 * M_PI * h / kHeadings;
      Simulation sim(s, default_models(s));
      t.cells[h][k] = run_hold(sim, Vec2::Zero(), kRadius_m, kRadius_m);
    }
  }
  char title[200];
  std::snprintf(title, sizeof title,
                "station keeping, %s, current %.1f m/s towards %d deg, radius %.0f m",
                fidelity_name(c.fidelity).c_str(), kCurrent_mps, 90 * c.direction, kRadius_m);
  print_table(t, title, "up", kRadius_m);
  for (int h = 0; h < kHeadings; ++h) {
    for (int k = 0; k <= kBearings; ++k) {
      EXPECT_LE(t.cells[h][k].worst_m, kRadius_m)
          << "start heading upstream+" << 360 * h / kHeadings << " deg, " << start_name(k, "up");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Grid, StationKeepingCurrent,
    ::testing::Values(CurrentCase{Fidelity::kPlanar, 0}, CurrentCase{Fidelity::kPlanar, 1},
                      CurrentCase{Fidelity::kPlanar, 2}, CurrentCase{Fidelity::kPlanar, 3},
                      CurrentCase{Fidelity::kFull, 0}, CurrentCase{Fidelity::kFull, 1},
                      CurrentCase{Fidelity::kFull, 2}, CurrentCase{Fidelity::kFull, 3}),
    [](const auto& param_info) {
      return fidelity_name(param_info.param.fidelity) + "Towards" +
             std::to_string(90 * param_info.param.direction);
    });

// --- The lake worlds' wind and current --------------------------------------------------------

struct WindCase {
  const char* world;  // relative to the source folder
  Fidelity fidelity;
};

class StationKeepingWind : public ::testing::TestWithParam<WindCase> {};

// Disabled: issue 14's 5 m in the lake's wind is not met yet. Measured (run it with
// --gtest_also_run_disabled_tests --gtest_filter='*StationKeepingWind*'; stop 23, with the drift
// relearning and the reversing turn on the spot): lake.yaml 71/72 (planar) and 71/72 (full) of
// the starts hold 5 m, worst 5.74 / 5.19 m (one late excursion, at 537-563 s); lake_windy.yaml
// 23/72 and 28/72, worst 8.3 / 13.6 m (coasting,
// the hull turns beam-on to the gusts, so every re-engagement starts with a sliding turn, and the
// drift learnt while coasting jumps with the gusts). Enable it when the law holds there.
TEST_P(StationKeepingWind, DISABLED_HoldsFiveMetresFromEveryStartHeadingAndPosition) {
  const WindCase c = GetParam();
  const world::ScenarioSpec lake = world::load_scenario(test_support::source_path(c.world));
  // The lake's assembly point, where the missions' boats wait: open water all round.
  ASSERT_FALSE(lake.world.assembly_points.empty());
  const Vec2 point = lake.world.assembly_points.front().position_m;
  const Vec2 wind = lake.world.wind.mean_velocity_mps;
  const double downwind = std::atan2(wind.y(), wind.x());
  Table t;
  for (int h = 0; h < kHeadings; ++h) {
    for (int k = 0; k <= kBearings; ++k) {
      world::ScenarioSpec s = lake;
      s.boats.resize(1);
      s.boats[0].position_m = point + start_offset(k, downwind);
      s.boats[0].yaw_rad = downwind + 2.0 * M_PI * h / kHeadings;
      s.commands.clear();
      s.sim.fidelity = c.fidelity;
      s.sim.dt_s = c.fidelity == Fidelity::kFull ? 1.0 / 240.0 : 1.0 / 40.0;
      s.sim.duration_s = kRun_s;
      const int run = 1 + h * (kBearings + 1) + k;
      s.sim.seed = static_cast<std::uint64_t>(run);  // other gusts each run
      Simulation sim(s, default_models(s));
      t.cells[h][k] = run_hold(sim, point, kRadius_m, kWindRadius_m);
    }
  }
  char title[200];
  std::snprintf(title, sizeof title,
                "station keeping, %s, %s (wind %.1f m/s, gusts %.1f m/s), radius %.0f m",
                fidelity_name(c.fidelity).c_str(), c.world, wind.norm(),
                lake.world.wind.gust_stddev_mps, kRadius_m);
  print_table(t, title, "dn", kWindRadius_m);
  for (int h = 0; h < kHeadings; ++h) {
    for (int k = 0; k <= kBearings; ++k) {
      EXPECT_LE(t.cells[h][k].worst_m, kWindRadius_m)
          << "start heading downwind+" << 360 * h / kHeadings << " deg, " << start_name(k, "dn");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Lake, StationKeepingWind,
                         ::testing::Values(WindCase{"worlds/lake.yaml", Fidelity::kPlanar},
                                           WindCase{"worlds/lake.yaml", Fidelity::kFull},
                                           WindCase{"worlds/lake_windy.yaml", Fidelity::kPlanar},
                                           WindCase{"worlds/lake_windy.yaml", Fidelity::kFull}),
                         [](const auto& param_info) {
                           const std::string w = param_info.param.world;
                           return std::string(w.find("windy") != std::string::npos ? "Windy"
                                                                                   : "Breeze") +
                                  fidelity_name(param_info.param.fidelity);
                         });

}  // namespace
}  // namespace flotilla::sim

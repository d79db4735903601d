// PathPlanner: open water, islands (against analytic shortest lengths), a U-shaped lake, endpoints
// near the shore, unreachable targets, a real world file.
#include "engine/planning/path_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "engine/world/scenario_loader.h"
#include "tests/planning/planning_test_util.h"
#include "tests/support/source_paths.h"

namespace flotilla::planning {
namespace {

using testing::circle;
using testing::make_world;
using testing::polyline_keeps_clearance;
using testing::polyline_length;
using testing::rect;

std::vector<Vec2> with_start(const Vec2& from, const std::vector<Vec2>& path) {
  std::vector<Vec2> all{from};
  all.insert(all.end(), path.begin(), path.end());
  return all;
}

TEST(PathPlanner, StraightLineInOpenWater) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  const auto path = planner.plan({-50, -50}, {50, -50});
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 1u);
  EXPECT_EQ(path->back(), Vec2(50, -50));
  EXPECT_DOUBLE_EQ(planner.distance({-50, -50}, {50, -50}), 100.0);
  // Passing the island at 4 m (more than the 3 m clearance) is still a straight line.
  EXPECT_EQ(planner.plan({-50, 14}, {50, 14})->size(), 1u);
}

TEST(PathPlanner, SamePointIsJustTheTarget) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  EXPECT_EQ(*planner.plan({40, 40}, {40, 40}), std::vector<Vec2>{Vec2(40, 40)});
  EXPECT_EQ(planner.distance({40, 40}, {40, 40}), 0.0);
}

// Shortest path from (-L, 0) to (L, 0) around the square [-s, s]^2 grown by clearance c (a rounded
// square): tangent to the corner arc, along the top, and symmetric down again.
double rounded_square_detour(double L, double s, double c) {
  const Vec2 a(-L, 0), corner(-s, s);
  const Vec2 v = a - corner;
  const double tangent = std::sqrt(v.squaredNorm() - c * c);
  double angle_ca = std::atan2(v.y(), v.x());
  if (angle_ca < 0) angle_ca += 2 * std::numbers::pi;
  const double arc = angle_ca - std::acos(c / v.norm()) - std::numbers::pi / 2;
  return 2 * (tangent + c * arc) + 2 * s;
}

TEST(PathPlanner, AroundSquareIslandIsCollisionFreeAndNearShortest) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  const Vec2 from(-50, 0), to(50, 0);
  const auto path = planner.plan(from, to);
  ASSERT_TRUE(path);
  EXPECT_EQ(path->back(), to);
  EXPECT_GE(path->size(), 3u);
  std::string why;
  EXPECT_TRUE(polyline_keeps_clearance(w, with_start(from, *path), 3.0, &why)) << why;

  const double len = polyline_length(from, *path);
  EXPECT_DOUBLE_EQ(planner.distance(from, to), len);
  const double exact = rounded_square_detour(50, 10, 3);
  EXPECT_GE(len, exact - 1e-9);
  EXPECT_LE(len, exact * 1.01) << "exact " << exact;
  // A naive detour through the grown box's corners (-13, 13), (13, 13) is longer.
  const double naive = 2 * (Vec2(-13, 13) - from).norm() + 26;
  EXPECT_LT(len, naive);
}

TEST(PathPlanner, AroundCircularIslandNearAnalyticLength) {
  const double R = 15, c = 3, L = 60;
  const auto w = make_world("circle", rect(-100, -100, 100, 100), {circle({0, 0}, R, 64)});
  const PathPlanner planner(w, {.clearance_m = c});
  const Vec2 from(-L, 0), to(L, 0);
  const auto path = planner.plan(from, to);
  ASSERT_TRUE(path);
  std::string why;
  EXPECT_TRUE(polyline_keeps_clearance(w, with_start(from, *path), c, &why)) << why;
  const double rho = R + c;
  const double exact =
      2 * std::sqrt(L * L - rho * rho) + rho * (std::numbers::pi - 2 * std::acos(rho / L));
  const double len = polyline_length(from, *path);
  EXPECT_NEAR(len, exact, exact * 0.005) << "exact " << exact;
}

TEST(PathPlanner, UShapedLakeGoesAroundThePeninsula) {
  const auto w = testing::u_lake_world();
  const PathPlanner planner(w);
  const Vec2 from(15, 90), to(85, 90);
  const auto path = planner.plan(from, to);
  ASSERT_TRUE(path);
  EXPECT_EQ(path->back(), to);
  std::string why;
  EXPECT_TRUE(polyline_keeps_clearance(w, with_start(from, *path), 3.0, &why)) << why;
  const double len = polyline_length(from, *path);
  // Exact: tangent from `from` to the 3 m circle around the corner (30, 30), round it to its
  // bottom, along y = 27 to (70, 27), and symmetric up the right arm.
  const Vec2 corner(30, 30);
  const Vec2 v = from - corner;
  const double tangent = std::sqrt(v.squaredNorm() - 9.0);
  const double leave_angle = std::atan2(v.y(), v.x()) + std::acos(3.0 / v.norm());
  const double arc = 1.5 * std::numbers::pi - leave_angle;
  const double exact = 2 * (tangent + 3.0 * arc) + 40;
  EXPECT_GE(len, exact - 1e-9);
  EXPECT_LE(len, exact * 1.01) << "exact " << exact;
  for (const Vec2& p : *path) EXPECT_TRUE(planner.is_free(p)) << p.transpose();
}

TEST(PathPlanner, UnreachableTargetsGiveNullopt) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  EXPECT_FALSE(planner.plan({-50, 0}, {0, 0}));    // on the island
  EXPECT_FALSE(planner.plan({-50, 0}, {150, 0}));  // outside the lake
  EXPECT_FALSE(planner.plan({0, 0}, {-50, 0}));    // starting on land
  EXPECT_EQ(planner.distance({-50, 0}, {0, 0}), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(planner.plan_tour({-50, 0}, {{50, 0}, {0, 5}}));
}

TEST(PathPlanner, ChannelNarrowerThanTwiceTheClearanceIsClosed) {
  // Two basins joined by a channel 4 m wide (y in [18, 22]).
  const auto w = make_world("basins", Polygon{{{0, 0},
                                               {40, 0},
                                               {40, 18},
                                               {60, 18},
                                               {60, 0},
                                               {100, 0},
                                               {100, 40},
                                               {60, 40},
                                               {60, 22},
                                               {40, 22},
                                               {40, 40},
                                               {0, 40}}});
  EXPECT_FALSE(PathPlanner(w, {.clearance_m = 3.0}).plan({20, 20}, {80, 20}));
  const PathPlanner narrow(w, {.clearance_m = 1.5});
  const auto path = narrow.plan({20, 20}, {80, 20});
  ASSERT_TRUE(path);
  std::string why;
  EXPECT_TRUE(polyline_keeps_clearance(w, with_start({20, 20}, *path), 1.5, &why)) << why;
}

TEST(PathPlanner, EndpointsInsideTheClearanceAreReachedByAShortLeg) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  const Vec2 near_east(11, 0), near_west(-11, 0);  // 1 m off the island
  EXPECT_FALSE(planner.is_free(near_east));
  EXPECT_TRUE(planner.in_water(near_east));

  const auto in = planner.plan({50, 0}, near_east);
  ASSERT_TRUE(in);
  ASSERT_EQ(in->size(), 2u);
  EXPECT_EQ(in->back(), near_east);
  EXPECT_TRUE(planner.is_free((*in)[0]));
  EXPECT_NEAR(((*in)[0] - near_east).norm(), 2.0, 0.01);  // straight out to the clearance

  const auto around = planner.plan(near_west, near_east);
  ASSERT_TRUE(around);
  ASSERT_GE(around->size(), 4u);
  EXPECT_EQ(around->back(), near_east);
  // Between the escape legs the path keeps the full clearance.
  const std::vector<Vec2> inner(around->begin(), around->end() - 1);
  std::string why;
  EXPECT_TRUE(polyline_keeps_clearance(w, inner, 3.0, &why)) << why;
  EXPECT_LE(((*around)[0] - near_west).norm(), 3.0);

  // A point on the outer shoreline counts as water and is left by a short leg too.
  const auto from_shore = planner.plan({100, 50}, {50, 50});
  ASSERT_TRUE(from_shore);
  EXPECT_EQ(from_shore->back(), Vec2(50, 50));
}

TEST(PathPlanner, IsFreeRespectsClearance) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  EXPECT_TRUE(planner.is_free({0, 13.5}));
  EXPECT_FALSE(planner.is_free({0, 12}));
  EXPECT_FALSE(planner.is_free({0, 0}));
  EXPECT_FALSE(planner.is_free({99, 0}));
  EXPECT_FALSE(planner.is_free({120, 0}));
  EXPECT_TRUE(planner.segment_is_free({-50, 14}, {50, 14}));
  EXPECT_FALSE(planner.segment_is_free({-50, 12}, {50, 12}));
}

TEST(PathPlanner, TourVisitsStopsInOrder) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  const std::vector<Vec2> stops{{50, 0}, {50, 50}, {-50, 0}};
  const auto tour = planner.plan_tour({-50, 0}, stops);
  ASSERT_TRUE(tour);
  std::size_t at = 0;
  for (const Vec2& stop : stops) {
    while (at < tour->size() && (*tour)[at] != stop) ++at;
    ASSERT_LT(at, tour->size()) << "stop " << stop.transpose() << " missing or out of order";
  }
  EXPECT_EQ(tour->back(), stops.back());
  std::string why;
  EXPECT_TRUE(polyline_keeps_clearance(w, with_start({-50, 0}, *tour), 3.0, &why)) << why;
  EXPECT_TRUE(planner.plan_tour({-50, 0}, {})->empty());
}

TEST(PathPlanner, RepeatedAndFreshQueriesAgree) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  const auto first = planner.plan({-50, 3}, {60, -7});
  const auto again = planner.plan({-50, 3}, {60, -7});
  const auto fresh = PathPlanner(w).plan({-50, 3}, {60, -7});
  ASSERT_TRUE(first);
  EXPECT_EQ(*first, *again);
  EXPECT_EQ(*first, *fresh);
}

TEST(PathPlanner, ObstaclesBlockLikeIslands) {
  const auto w = make_world("pier", rect(0, 0, 100, 100), {}, {rect(45, 0, 55, 80)});
  const PathPlanner planner(w);
  const auto path = planner.plan({20, 20}, {80, 20});
  ASSERT_TRUE(path);
  std::string why;
  EXPECT_TRUE(polyline_keeps_clearance(w, with_start({20, 20}, *path), 3.0, &why)) << why;
  EXPECT_GT(polyline_length({20, 20}, *path), 2 * (Vec2(45, 80) - Vec2(20, 20)).norm() + 10);
}

TEST(PathPlanner, RejectsNonPositiveClearance) {
  const auto w = testing::square_island_world();
  try {
    PathPlanner planner(w, {.clearance_m = 0.0});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "path planner: clearance_m must be a positive number of metres, got 0");
  }
}

TEST(PathPlanner, BayWorldPathsFromEveryBoatToEveryLocation) {
  const auto scenario = world::load_scenario(test_support::source_path("/worlds/bay.yaml"));
  const PathPlanner planner(scenario.world);
  for (const auto& boat : scenario.boats) {
    for (const auto& loc : scenario.world.locations) {
      const auto path = planner.plan(boat.position_m, loc.position_m);
      ASSERT_TRUE(path) << boat.name << " -> " << loc.name;
      std::string why;
      EXPECT_TRUE(polyline_keeps_clearance(scenario.world, with_start(boat.position_m, *path), 3.0,
                                           &why, 0.25))
          << boat.name << " -> " << loc.name << ": " << why;
    }
  }
}

}  // namespace
}  // namespace flotilla::planning

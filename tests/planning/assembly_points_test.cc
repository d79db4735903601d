// Assembly points (distinct, spaced, free, ring order) and the boat-to-point assignment.
#include "engine/planning/assembly_points.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/planning/planning_test_util.h"

namespace flotilla::planning {
namespace {

double euclid(const Vec2& a, const Vec2& b) {
  return (a - b).norm();
}

void expect_valid(const std::vector<Vec2>& pts, const Vec2& center, double spacing,
                  const PathPlanner& planner) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_TRUE(planner.is_free(pts[i])) << i << ": " << pts[i].transpose();
    EXPECT_LT(planner.distance(pts[0], pts[i]), 1e9) << i;
    if (i > 0) {
      EXPECT_GE((pts[i] - center).norm(), (pts[i - 1] - center).norm() - 1e-9) << i;
    }
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE((pts[i] - pts[j]).norm(), spacing) << i << "," << j;
  }
}

TEST(AssemblyPoints, OpenWaterStartsAtTheCentreThenTheFirstRing) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  const Vec2 center(50, 50);
  const auto pts = assembly_points(center, 8, 10.0, planner);
  ASSERT_EQ(pts.size(), 8u);
  EXPECT_EQ(pts[0], center);
  for (int i = 1; i <= 6; ++i) EXPECT_NEAR((pts[i] - center).norm(), 10.0, 1e-6) << i;
  EXPECT_NEAR((pts[7] - center).norm(), 20.0, 1e-6);
  EXPECT_NEAR(pts[1].y(), 50.0, 1e-9);  // the first ring starts east
  expect_valid(pts, center, 10.0, planner);
}

TEST(AssemblyPoints, IslandNextToTheCentreIsAvoided) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  const Vec2 center(12, 0);  // 2 m off the island's east side: not free itself
  const auto pts = assembly_points(center, 6, 5.0, planner);
  ASSERT_EQ(pts.size(), 6u);
  EXPECT_NE(pts[0], center);
  expect_valid(pts, center, 5.0, planner);
  for (const Vec2& p : pts) EXPECT_GE(p.x(), 13.0 - 1e-9);  // none west of the clearance line
}

TEST(AssemblyPoints, ReportsWhenTheyDoNotFit) {
  const auto w = testing::make_world("pond", testing::rect(0, 0, 20, 20));
  const PathPlanner planner(w);
  EXPECT_TRUE(assembly_points({10, 10}, 0, 5.0, planner).empty());
  try {
    assembly_points({10, 10}, 5, 10.0, planner);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "assembly points: only 1 of 5 points at least 10 m apart fit in the free water of "
                 "world 'pond' around (10, 10); use a smaller spacing or another centre");
  }
  EXPECT_THROW(assembly_points({10, 10}, 2, 0.0, planner), std::invalid_argument);
}

TEST(AssignPoints, NearestBoatsTakeNearestPoints) {
  EXPECT_EQ(assign_points({{0, 0}, {100, 0}}, {{90, 0}, {10, 0}, {50, 50}}, euclid),
            (std::vector<int>{1, 0}));
}

TEST(AssignPoints, SwapsImproveOnGreedy) {
  // Greedy gives boat 0 the shared nearest point (1 m; tie broken to boat 0), leaving boat 1 12 m
  // to go; swapping gives a sum of 11 instead of 13.
  EXPECT_EQ(assign_points({{0, 0}, {2, 0}}, {{1, 0}, {-10, 0}}, euclid), (std::vector<int>{1, 0}));
}

TEST(AssignPoints, NeedsAPointPerBoat) {
  try {
    assign_points({{0, 0}, {2, 0}}, {{1, 0}}, euclid);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "assign points: 2 boats but only 1 points");
  }
}

TEST(AssignPoints, WithPlannerDistancesAroundAnIsland) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  const std::vector<Vec2> boats{{-40, 0}, {40, 0}, {0, 40}};
  const auto pts = assembly_points({0, -30}, 3, 8.0, planner);
  auto dist = [&planner](const Vec2& a, const Vec2& b) { return planner.distance(a, b); };
  const auto assignment = assign_points(boats, pts, dist);
  ASSERT_EQ(assignment.size(), 3u);
  EXPECT_NE(assignment[0], assignment[1]);
  EXPECT_NE(assignment[0], assignment[2]);
  EXPECT_NE(assignment[1], assignment[2]);
}

}  // namespace
}  // namespace flotilla::planning

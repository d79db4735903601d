// Seeded measurement locations: deterministic, spaced, free, inside a region; error messages.
#include "engine/planning/location_generator.h"

#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>

#include "tests/planning/planning_test_util.h"

namespace flotilla::planning {
namespace {

std::string error_of(const PathPlanner& planner, const LocationRequest& request, RngStream rng) {
  try {
    generate_locations(planner, request, rng);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

TEST(LocationGenerator, DeterministicPerSeedSpacedAndFree) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  const LocationRequest request{.count = 30, .min_spacing_m = 15.0};
  RngStream a(derive_seed(42, "locations")), b(derive_seed(42, "locations")),
      c(derive_seed(43, "locations"));
  const auto first = generate_locations(planner, request, a);
  const auto second = generate_locations(planner, request, b);
  const auto other = generate_locations(planner, request, c);
  ASSERT_EQ(first.size(), 30u);
  EXPECT_EQ(first, second);
  EXPECT_NE(first, other);
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_TRUE(planner.is_free(first[i])) << first[i].transpose();
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((first[i] - first[j]).norm(), 15.0);
  }
}

TEST(LocationGenerator, InsideARegionAndReachable) {
  const auto w = testing::u_lake_world();
  const PathPlanner planner(w);
  const Polygon right_arm = testing::rect(70, 40, 100, 100);
  RngStream rng(7);
  const auto locs = generate_locations(
      planner,
      {.count = 6, .min_spacing_m = 5.0, .region = right_arm, .reachable_from = Vec2(15, 15)}, rng);
  ASSERT_EQ(locs.size(), 6u);
  for (const Vec2& p : locs) {
    EXPECT_TRUE(contains(right_arm, p));
    EXPECT_TRUE(planner.is_free(p));
    EXPECT_LT(planner.distance({15, 15}, p), 1e9);
  }
}

TEST(LocationGenerator, ErrorWhenTheyCannotBePlaced) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  // The region is the island itself: nothing there is water.
  EXPECT_EQ(error_of(planner,
                     {.count = 3,
                      .min_spacing_m = 1.0,
                      .region = testing::rect(-5, -5, 5, 5),
                      .max_tries_per_location = 10},
                     RngStream(1)),
            "location generator: cannot place 3 locations at least 1 m apart in the free water "
            "(clearance 3 m) of world 'square' inside the given region: placed 0 after 30 tries; "
            "lower the count or the spacing, or enlarge the region");
  // Far too many for the lake: some are placed before the budget runs out.
  const std::string crowded = error_of(
      planner, {.count = 100, .min_spacing_m = 40.0, .max_tries_per_location = 50}, RngStream(2));
  EXPECT_TRUE(std::regex_match(
      crowded,
      std::regex("location generator: cannot place 100 locations at least 40 m apart in "
                 "the free water \\(clearance 3 m\\) of world 'square': placed [1-9][0-9]? "
                 "after 5000 tries; lower the count or the spacing, or enlarge the region")))
      << crowded;
}

TEST(LocationGenerator, InvalidRequests) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  EXPECT_EQ(error_of(planner, {.count = -1}, RngStream(1)),
            "location generator: count must not be negative, got -1");
  EXPECT_EQ(error_of(planner, {.count = 1, .min_spacing_m = -2}, RngStream(1)),
            "location generator: min_spacing_m must be a non-negative number of metres, got -2");
  EXPECT_EQ(error_of(planner, {.count = 1, .region = Polygon{{{0, 0}, {1, 1}}}}, RngStream(1)),
            "location generator: the region needs at least 3 points, got 2");
  EXPECT_EQ(error_of(planner, {.count = 1, .max_tries_per_location = 0}, RngStream(1)),
            "location generator: max_tries_per_location must be positive, got 0");
  RngStream rng(1);
  EXPECT_TRUE(generate_locations(planner, {.count = 0}, rng).empty());
}

}  // namespace
}  // namespace flotilla::planning

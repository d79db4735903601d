// Sequential single-item auctions and nearest-neighbour tours: known answers, a step-by-step
// brute-force reference, options, and the planner's distance.
#include "engine/planning/allocation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>

#include "engine/core/rng.h"
#include "engine/planning/path_planner.h"
#include "tests/planning/planning_test_util.h"

namespace flotilla::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double euclid(const Vec2& a, const Vec2& b) {
  return (a - b).norm();
}

TEST(NearestNeighbour, KnownOrderWithTieToLowestIndex) {
  const std::vector<Vec2> pts{{10, 0}, {1, 0}, {5, 0}, {-3, 0}};
  // From 0: (1,0); from there (5,0) and (-3,0) are both 4 away -> index 2 first; then (10,0),
  // (-3,0).
  EXPECT_EQ(nearest_neighbour_order({0, 0}, pts, {0, 1, 2, 3}, euclid),
            (std::vector<int>{1, 2, 0, 3}));
  EXPECT_DOUBLE_EQ(nearest_neighbour_cost({0, 0}, pts, {0, 1, 2, 3}, euclid), 1 + 4 + 5 + 13);
  EXPECT_EQ(nearest_neighbour_order({0, 0}, pts, {3, 0}, euclid), (std::vector<int>{3, 0}));
  EXPECT_EQ(nearest_neighbour_cost({0, 0}, pts, {}, euclid), 0.0);
  EXPECT_THROW(nearest_neighbour_order({0, 0}, pts, {4}, euclid), std::invalid_argument);
}

TEST(NearestNeighbour, UnreachablePointsComeLast) {
  const std::vector<Vec2> pts{{1, 0}, {2, 0}, {3, 0}};
  auto dist = [](const Vec2& a, const Vec2& b) { return b.x() == 2 ? kInf : (a - b).norm(); };
  EXPECT_EQ(nearest_neighbour_order({0, 0}, pts, {0, 1, 2}, dist), (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(nearest_neighbour_cost({0, 0}, pts, {0, 1, 2}, dist), kInf);
}

TEST(Auction, BoatsAtOppositeEndsTakeTheirOwnClusters) {
  const std::vector<Vec2> boats{{0, 0}, {100, 0}};
  // Interleaved: even indices near the west boat, odd near the east boat.
  const std::vector<Vec2> locs{{10, 2}, {92, -1}, {5, 5}, {88, 4}, {14, -3}, {95, 3}};
  const auto routes = allocate_sequential_auction(boats, locs, euclid);
  ASSERT_EQ(routes.size(), 2u);
  EXPECT_EQ(routes[0], (std::vector<int>{2, 0, 4}));
  EXPECT_EQ(routes[1], (std::vector<int>{5, 1, 3}));
}

// Reference: the rule written out naively with sets, one auction step at a time.
double ref_nn_cost(const Vec2& start, std::set<int> left, const std::vector<Vec2>& locs) {
  double cost = 0;
  Vec2 at = start;
  while (!left.empty()) {
    int best = -1;
    for (int i : left) {
      if (best < 0 || euclid(at, locs[i]) < euclid(at, locs[best])) best = i;
    }
    cost += euclid(at, locs[best]);
    at = locs[best];
    left.erase(best);
  }
  return cost;
}

TEST(Auction, EqualsStepByStepBruteForceOnRandomInstances) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    RngStream rng(seed, "auction-test");
    std::vector<Vec2> boats(3), locs(9);
    for (auto& b : boats) b = Vec2(rng.uniform(0, 100), rng.uniform(0, 100));
    for (auto& l : locs) l = Vec2(rng.uniform(0, 100), rng.uniform(0, 100));

    for (const AuctionOrder order : {AuctionOrder::kInputOrder, AuctionOrder::kCheapestFirst}) {
      std::vector<std::set<int>> mine(boats.size());
      std::set<int> open;
      for (int l = 0; l < 9; ++l) open.insert(l);
      while (!open.empty()) {
        double best = kInf;
        int wb = -1, wl = -1;
        for (int l : open) {
          for (int b = 0; b < 3; ++b) {
            std::set<int> with = mine[b];
            with.insert(l);
            const double inc =
                ref_nn_cost(boats[b], with, locs) - ref_nn_cost(boats[b], mine[b], locs);
            if (inc < best) {
              best = inc;
              wb = b;
              wl = l;
            }
          }
          if (order == AuctionOrder::kInputOrder) break;  // only the lowest open index is auctioned
        }
        mine[wb].insert(wl);
        open.erase(wl);
      }
      const auto result = run_sequential_auction(boats, locs, euclid, {.order = order});
      for (int b = 0; b < 3; ++b) {
        const std::set<int> got(result.routes[b].begin(), result.routes[b].end());
        EXPECT_EQ(got, mine[b]) << "seed " << seed << " boat " << b;
        const std::vector<int> subset(mine[b].begin(), mine[b].end());
        EXPECT_EQ(result.routes[b], nearest_neighbour_order(boats[b], locs, subset, euclid));
        EXPECT_NEAR(result.costs[b], ref_nn_cost(boats[b], mine[b], locs), 1e-9);
      }
      EXPECT_TRUE(result.unassigned.empty());
    }
  }
}

TEST(Auction, TiesGoToTheLowestBoatIndex) {
  const auto routes = allocate_sequential_auction({{-1, 0}, {1, 0}}, {{0, 0}}, euclid);
  EXPECT_EQ(routes[0], std::vector<int>{0});
  EXPECT_TRUE(routes[1].empty());
}

TEST(Auction, UnavailableBoatsGetNothingAndUnreachableLocationsAreReported) {
  const std::vector<Vec2> boats{{0, 0}, {100, 0}};
  const std::vector<Vec2> locs{{90, 0}, {500, 0}, {10, 0}};
  auto dist = [](const Vec2& a, const Vec2& b) {
    return (a.x() == 500 || b.x() == 500) ? kInf : (a - b).norm();
  };
  const auto result = run_sequential_auction(boats, locs, dist, {.available = {true, false}});
  EXPECT_EQ(result.routes[0], (std::vector<int>{2, 0}));
  EXPECT_TRUE(result.routes[1].empty());
  EXPECT_EQ(result.unassigned, std::vector<int>{1});
  EXPECT_DOUBLE_EQ(result.costs[0], 90.0);
  EXPECT_EQ(result.costs[1], 0.0);
}

TEST(Auction, TotalCostBidBalancesAndHonoursOffsets) {
  // Four locations in a row between the boats' lines: by cost increase the first boat takes all
  // (each next one adds only 10 m), by total cost the second boat gets some.
  const std::vector<Vec2> boats{{0, 0}, {0, 10}};
  const std::vector<Vec2> locs{{10, 5}, {20, 5}, {30, 5}, {40, 5}};
  const auto increase = allocate_sequential_auction(boats, locs, euclid);
  EXPECT_EQ(increase[0], (std::vector<int>{0, 1, 2, 3}));
  const auto total = run_sequential_auction(boats, locs, euclid, {.bid = AuctionBid::kTotalCost});
  EXPECT_FALSE(total.routes[0].empty());
  EXPECT_FALSE(total.routes[1].empty());
  // A large offset on boat 0 (still busy) sends everything to boat 1.
  const auto busy = run_sequential_auction(
      boats, locs, euclid, {.bid = AuctionBid::kTotalCost, .cost_offset = {1000, 0}});
  EXPECT_TRUE(busy.routes[0].empty());
  EXPECT_EQ(busy.routes[1].size(), 4u);
}

TEST(Auction, RejectsOptionsOfTheWrongSize) {
  try {
    run_sequential_auction({{0, 0}, {1, 1}}, {{5, 5}}, euclid, {.available = {true}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "sequential auction: available has 1 entries for 2 boats (give one per boat, or "
                 "none)");
  }
}

TEST(Auction, AsksEachDistanceAtMostOnce) {
  int calls = 0;
  auto counting = [&calls](const Vec2& a, const Vec2& b) {
    ++calls;
    return (a - b).norm();
  };
  RngStream rng(3);
  std::vector<Vec2> boats(5), locs(30);
  for (auto& b : boats) b = Vec2(rng.uniform(0, 100), rng.uniform(0, 100));
  for (auto& l : locs) l = Vec2(rng.uniform(0, 100), rng.uniform(0, 100));
  allocate_sequential_auction(boats, locs, counting);
  EXPECT_LE(calls, 35 * 30);
}

TEST(Auction, WithThePlannerEveryLocationGoesToExactlyOneBoat) {
  const auto w = testing::square_island_world();
  const PathPlanner planner(w);
  const std::vector<Vec2> boats{{-80, 0}, {80, 0}, {0, -80}};
  std::vector<Vec2> locs;
  for (int i = 0; i < 12; ++i) locs.emplace_back(-60 + 11 * i, (i % 2 ? 30 : -30));
  auto dist = [&planner](const Vec2& a, const Vec2& b) { return planner.distance(a, b); };
  const auto routes = allocate_sequential_auction(boats, locs, dist);
  std::vector<int> all;
  for (const auto& r : routes) all.insert(all.end(), r.begin(), r.end());
  std::sort(all.begin(), all.end());
  std::vector<int> expected(12);
  for (int i = 0; i < 12; ++i) expected[i] = i;
  EXPECT_EQ(all, expected);
  EXPECT_EQ(routes, allocate_sequential_auction(boats, locs, dist));  // deterministic
}

}  // namespace
}  // namespace flotilla::planning

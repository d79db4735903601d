// Task allocation by sequential single-item auctions (thesis 5.3 and its footnote): measurement
// locations are given to boats one at a time, with path costs from the nearest-neighbour tour.
#pragma once

#include <functional>
#include <vector>

#include "engine/core/geometry.h"

namespace flotilla::planning {

// Travel cost between two points (metres of path, seconds, ...); +infinity when unreachable.
// Need not be symmetric. PathPlanner::distance fits.
using DistanceFn = std::function<double(const Vec2&, const Vec2&)>;

// Which locations are auctioned when.
enum class AuctionOrder {
  kInputOrder,    // location 0, 1, 2, ... each goes to its best bidder (the thesis' description)
  kCheapestFirst  // each round, of all unassigned locations, the one with the lowest best bid
                  // (the classic SSI auction); ties: the lowest location index
};

// What a boat bids for a location.
enum class AuctionBid {
  kCostIncrease,  // cost(with the location) - cost(without it): "the path cost grows least"
  kTotalCost      // cost(with the location) + cost_offset: "the lowest path cost" (load balancing)
};

struct AuctionOptions {
  AuctionOrder order = AuctionOrder::kInputOrder;
  AuctionBid bid = AuctionBid::kCostIncrease;
  // Per boat (empty = all 0): a cost the boat carries before its tour (e.g. the rest of a job it
  // is finishing). Added to its bids under kTotalCost; no effect on a cost increase.
  std::vector<double> cost_offset{};
  // Per boat (empty = all true): unavailable boats take part in no auction and get no locations.
  std::vector<bool> available{};
};

struct AuctionResult {
  // Per boat, its locations (indices into `locations`) in nearest-neighbour visiting order.
  std::vector<std::vector<int>> routes;
  // Per boat, the nearest-neighbour tour cost of its route (without the offset).
  std::vector<double> costs;
  // Locations no available boat can reach (every bid infinite), in increasing index order.
  std::vector<int> unassigned;
};

// The nearest-neighbour tour from `start` over points[subset]: the next point is always the
// closest one to the current point (ties: the lowest index into `points`); unreachable points
// (infinite distance) come last, lowest index first. Returns the subset's indices in visiting
// order.
std::vector<int> nearest_neighbour_order(const Vec2& start, const std::vector<Vec2>& points,
                                         const std::vector<int>& subset,
                                         const DistanceFn& distance);
// Length of that tour (sum of the legs; +infinity when a point is unreachable; 0 for none).
double nearest_neighbour_cost(const Vec2& start, const std::vector<Vec2>& points,
                              const std::vector<int>& subset, const DistanceFn& distance);

// Sequential single-item auction. Each location in turn (see AuctionOrder) goes to the available
// boat with the lowest bid (see AuctionBid), where a boat's path cost is the nearest-neighbour tour
// cost from its position over its assigned locations plus the new one. Ties: the lowest boat index.
// A location whose bids are all infinite is left unassigned. Each distance between two of the
// given points is asked of `distance` at most once (memoised here). Deterministic.
// Throws std::invalid_argument when cost_offset or available is non-empty and not one per boat.
AuctionResult run_sequential_auction(const std::vector<Vec2>& boats,
                                     const std::vector<Vec2>& locations, const DistanceFn& distance,
                                     const AuctionOptions& options = {});

// run_sequential_auction(...).routes with the default options.
std::vector<std::vector<int>> allocate_sequential_auction(const std::vector<Vec2>& boats,
                                                          const std::vector<Vec2>& locations,
                                                          const DistanceFn& distance);

}  // namespace flotilla::planning

// Sequential single-item auctions with nearest-neighbour path costs.
#include "engine/planning/allocation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace flotilla::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Distances between a fixed set of points, each asked of the user's function at most once.
class DistanceMemo {
 public:
  DistanceMemo(std::vector<Vec2> points, const DistanceFn& fn)
      : points_(std::move(points)),
        fn_(fn),
        values_(points_.size() * points_.size(), std::numeric_limits<double>::quiet_NaN()) {}

  double operator()(int from, int to) {
    double& v =
        values_[static_cast<std::size_t>(from) * points_.size() + static_cast<std::size_t>(to)];
    if (std::isnan(v)) {
      v = fn_(points_[static_cast<std::size_t>(from)], points_[static_cast<std::size_t>(to)]);
      if (std::isnan(v)) v = kInf;  // a broken distance counts as unreachable
    }
    return v;
  }

 private:
  std::vector<Vec2> points_;
  const DistanceFn& fn_;
  std::vector<double> values_;
};

struct Tour {
  std::vector<int> order;  // the members in visiting order
  double cost = 0.0;
};

// Nearest-neighbour tour from point `start` over `members` (point indices, sorted ascending, so
// that the strict < below breaks ties towards the lowest index).
Tour nn_tour(int start, std::vector<int> members, DistanceMemo& dist) {
  Tour tour;
  int at = start;
  while (!members.empty()) {
    std::size_t best = 0;
    double best_d = kInf;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const double d = dist(at, members[k]);
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    if (best_d == kInf) {  // the rest cannot be reached: append in index order
      tour.order.insert(tour.order.end(), members.begin(), members.end());
      tour.cost = kInf;
      return tour;
    }
    tour.cost += best_d;
    at = members[best];
    tour.order.push_back(at);
    members.erase(members.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return tour;
}

Tour nn_subset(const Vec2& start, const std::vector<Vec2>& points, const std::vector<int>& subset,
               const DistanceFn& distance) {
  std::vector<Vec2> all;
  all.reserve(points.size() + 1);
  all.push_back(start);
  all.insert(all.end(), points.begin(), points.end());
  std::vector<int> members;
  members.reserve(subset.size());
  for (int i : subset) {
    if (i < 0 || static_cast<std::size_t>(i) >= points.size()) {
      throw std::invalid_argument("nearest-neighbour tour: index " + std::to_string(i) +
                                  " is not one of the " + std::to_string(points.size()) +
                                  " points");
    }
    members.push_back(i + 1);
  }
  std::sort(members.begin(), members.end());
  DistanceMemo memo(std::move(all), distance);
  Tour tour = nn_tour(0, std::move(members), memo);
  for (int& i : tour.order) --i;
  return tour;
}

}  // namespace

std::vector<int> nearest_neighbour_order(const Vec2& start, const std::vector<Vec2>& points,
                                         const std::vector<int>& subset,
                                         const DistanceFn& distance) {
  return nn_subset(start, points, subset, distance).order;
}

double nearest_neighbour_cost(const Vec2& start, const std::vector<Vec2>& points,
                              const std::vector<int>& subset, const DistanceFn& distance) {
  return nn_subset(start, points, subset, distance).cost;
}

AuctionResult run_sequential_auction(const std::vector<Vec2>& boats,
                                     const std::vector<Vec2>& locations, const DistanceFn& distance,
                                     const AuctionOptions& options) {
  const std::size_t nb = boats.size(), nl = locations.size();
  auto per_boat = [nb](std::size_t size, const char* what) {
    if (size != 0 && size != nb) {
      throw std::invalid_argument(std::string("sequential auction: ") + what + " has " +
                                  std::to_string(size) + " entries for " + std::to_string(nb) +
                                  " boats (give one per boat, or none)");
    }
  };
  per_boat(options.cost_offset.size(), "cost_offset");
  per_boat(options.available.size(), "available");
  for (double o : options.cost_offset) {
    if (!std::isfinite(o)) {
      throw std::invalid_argument(
          "sequential auction: cost_offset must be finite (mark a boat unavailable instead)");
    }
  }
  auto available = [&](std::size_t b) { return options.available.empty() || options.available[b]; };
  auto offset = [&](std::size_t b) {
    return options.cost_offset.empty() ? 0.0 : options.cost_offset[b];
  };

  // Point indices: boat b is b, location l is nb + l.
  std::vector<Vec2> points = boats;
  points.insert(points.end(), locations.begin(), locations.end());
  DistanceMemo dist(std::move(points), distance);

  std::vector<std::vector<int>> members(nb);  // sorted point indices of each boat's locations
  std::vector<double> cost(nb, 0.0);
  auto with = [&](std::size_t b, std::size_t l) {
    std::vector<int> m = members[b];
    m.insert(std::lower_bound(m.begin(), m.end(), static_cast<int>(nb + l)),
             static_cast<int>(nb + l));
    return m;
  };
  auto bid = [&](std::size_t b, std::size_t l) {
    if (!available(b)) return kInf;
    const double c = nn_tour(static_cast<int>(b), with(b, l), dist).cost;
    if (c == kInf) return kInf;
    return options.bid == AuctionBid::kCostIncrease ? c - cost[b] : c + offset(b);
  };
  auto award = [&](std::size_t b, std::size_t l) {
    members[b] = with(b, l);
    cost[b] = nn_tour(static_cast<int>(b), members[b], dist).cost;
  };

  AuctionResult result;
  if (options.order == AuctionOrder::kInputOrder) {
    for (std::size_t l = 0; l < nl; ++l) {
      double best = kInf;
      std::size_t winner = nb;
      for (std::size_t b = 0; b < nb; ++b) {
        const double v = bid(b, l);
        if (v < best) {
          best = v;
          winner = b;
        }
      }
      if (winner == nb) {
        result.unassigned.push_back(static_cast<int>(l));
      } else {
        award(winner, l);
      }
    }
  } else {
    // bids[l * nb + b]; only the winner's column changes after an award.
    std::vector<double> bids(nl * nb);
    for (std::size_t l = 0; l < nl; ++l) {
      for (std::size_t b = 0; b < nb; ++b) bids[l * nb + b] = bid(b, l);
    }
    std::vector<bool> open(nl, true);
    for (std::size_t round = 0; round < nl; ++round) {
      double best = kInf;
      std::size_t wl = nl, wb = nb;
      for (std::size_t l = 0; l < nl; ++l) {
        if (!open[l]) continue;
        for (std::size_t b = 0; b < nb; ++b) {
          if (bids[l * nb + b] < best) {
            best = bids[l * nb + b];
            wl = l;
            wb = b;
          }
        }
      }
      if (wl == nl) break;  // every remaining bid is infinite
      award(wb, wl);
      open[wl] = false;
      for (std::size_t l = 0; l < nl; ++l) {
        if (open[l]) bids[l * nb + wb] = bid(wb, l);
      }
    }
    for (std::size_t l = 0; l < nl; ++l) {
      if (open[l]) result.unassigned.push_back(static_cast<int>(l));
    }
  }

  result.routes.resize(nb);
  result.costs.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    Tour tour = nn_tour(static_cast<int>(b), members[b], dist);
    for (int p : tour.order) result.routes[b].push_back(p - static_cast<int>(nb));
    result.costs[b] = tour.cost;
  }
  return result;
}

std::vector<std::vector<int>> allocate_sequential_auction(const std::vector<Vec2>& boats,
                                                          const std::vector<Vec2>& locations,
                                                          const DistanceFn& distance) {
  return run_sequential_auction(boats, locations, distance).routes;
}

}  // namespace flotilla::planning

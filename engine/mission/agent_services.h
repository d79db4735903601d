// The agent services (thesis 5.3): answers to AllocationRequest (sequential single-item auctions
// over the locations not visited yet), PathRequest (paths around islands and obstacles) and
// AssembleLocationRequest (a distinct safe point per boat), computed from the boats' positions now.
#pragma once

#include <map>
#include <vector>

#include "engine/core/geometry.h"
#include "engine/planning/allocation.h"
#include "engine/planning/path_planner.h"
#include "engine/spn/value.h"

namespace flotilla::mission {

class AgentServices {
 public:
  AgentServices(const planning::PathPlanner& planner, planning::AuctionOptions auction = {})
      : planner_(&planner), auction_(std::move(auction)) {}

  // Locations (in the order given) assigned to the boats by a sequential single-item auction
  // (the options given at construction); each boat's list in visiting order.
  // `positions` is per proxy, in the order the proxies are to bid (ties go to the earlier one).
  spn::ProxyPaths allocate(const std::vector<std::pair<spn::ProxyId, Vec2>>& positions,
                           const std::vector<spn::Point>& locations) const;
  // A path per proxy from its position through its assigned points in order.
  spn::ProxyPaths plan_paths(const std::vector<std::pair<spn::ProxyId, Vec2>>& positions,
                             const spn::ProxyPaths& assignment) const;
  // A path per proxy to its own safe point near `center`, `spacing_m` apart.
  spn::ProxyPaths assemble(const std::vector<std::pair<spn::ProxyId, Vec2>>& positions,
                           const Vec2& center, double spacing_m) const;

  const planning::PathPlanner& planner() const { return *planner_; }

 private:
  std::vector<spn::Point> path_to(const Vec2& from, const Vec2& to) const;
  const planning::PathPlanner* planner_;
  planning::AuctionOptions auction_;
};

spn::Point to_point(const Vec2& v);
Vec2 to_vec2(const spn::Point& p);

}  // namespace flotilla::mission

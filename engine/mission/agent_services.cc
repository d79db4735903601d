// The agent services: auctions, paths and safe points, all from engine/planning.
#include "engine/mission/agent_services.h"

#include "engine/planning/allocation.h"
#include "engine/planning/assembly_points.h"

namespace flotilla::mission {

spn::Point to_point(const Vec2& v) {
  return spn::Point{v.x(), v.y()};
}

Vec2 to_vec2(const spn::Point& p) {
  return Vec2(p.x, p.y);
}

std::vector<spn::Point> AgentServices::path_to(const Vec2& from, const Vec2& to) const {
  std::vector<spn::Point> out;
  if (auto leg = planner_->plan(from, to)) {
    for (const Vec2& p : *leg) out.push_back(to_point(p));
  } else {
    out.push_back(to_point(to));  // no free path: straight there (the controller does its best)
  }
  return out;
}

spn::ProxyPaths AgentServices::allocate(const std::vector<std::pair<spn::ProxyId, Vec2>>& positions,
                                        const std::vector<spn::Point>& locations) const {
  std::vector<Vec2> boats, points;
  for (const auto& [proxy, p] : positions) boats.push_back(p);
  for (const spn::Point& p : locations) points.push_back(to_vec2(p));
  const planning::DistanceFn distance = [this](const Vec2& a, const Vec2& b) {
    return planner_->distance(a, b);
  };
  const auto routes = planning::run_sequential_auction(boats, points, distance, auction_).routes;
  spn::ProxyPaths out;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    std::vector<spn::Point>& route = out[positions[i].first];
    for (int index : routes[i]) route.push_back(locations[static_cast<std::size_t>(index)]);
  }
  return out;
}

spn::ProxyPaths AgentServices::plan_paths(
    const std::vector<std::pair<spn::ProxyId, Vec2>>& positions,
    const spn::ProxyPaths& assignment) const {
  spn::ProxyPaths out;
  for (const auto& [proxy, start] : positions) {
    auto it = assignment.find(proxy);
    std::vector<spn::Point>& path = out[proxy];
    if (it == assignment.end()) continue;
    Vec2 from = start;
    for (const spn::Point& stop : it->second) {
      const std::vector<spn::Point> leg = path_to(from, to_vec2(stop));
      path.insert(path.end(), leg.begin(), leg.end());
      path.back() = stop;  // the stop itself, exactly (visits are recognised by position)
      from = to_vec2(stop);
    }
  }
  return out;
}

spn::ProxyPaths AgentServices::assemble(const std::vector<std::pair<spn::ProxyId, Vec2>>& positions,
                                        const Vec2& center, double spacing_m) const {
  const auto points =
      planning::assembly_points(center, static_cast<int>(positions.size()), spacing_m, *planner_);
  std::vector<Vec2> boats;
  for (const auto& [proxy, p] : positions) boats.push_back(p);
  const planning::DistanceFn distance = [this](const Vec2& a, const Vec2& b) {
    return planner_->distance(a, b);
  };
  const std::vector<int> which = planning::assign_points(boats, points, distance);
  spn::ProxyPaths out;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec2 target =
        i < which.size() && which[i] >= 0 ? points[static_cast<std::size_t>(which[i])] : center;
    out[positions[i].first] = path_to(positions[i].second, target);
  }
  return out;
}

}  // namespace flotilla::mission

// The boat proxy: orders to controller commands, path memory and resumption, visits and replies.
#include "engine/mission/boat_proxy.h"

namespace flotilla::mission {

int LocationIndex::find(const Vec2& p) const {
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    if (positions_[i] == p) return static_cast<int>(i);
  }
  return -1;
}

BoatProxy::BoatProxy(BoatIndex boat, const planning::PathPlanner& planner,
                     const LocationIndex& locations, ProxyConfig config)
    : boat_(boat), planner_(&planner), locations_(&locations), config_(config) {}

std::optional<ArrivalReply> BoatProxy::execute_path(sim::Simulation& sim, const Order& order,
                                                    const std::vector<Vec2>& path) {
  if (lost_) return std::nullopt;
  int k = -1;
  for (std::size_t i = 0; i < known_.size(); ++i) {
    if (known_[i].points == path) k = static_cast<int>(i);
  }
  if (k < 0) {
    known_.push_back(KnownPath{path, 0});
    k = static_cast<int>(known_.size()) - 1;
  }
  return follow_known(sim, k, order);
}

std::optional<ArrivalReply> BoatProxy::resume(sim::Simulation& sim, const Order& order) {
  if (lost_) return std::nullopt;
  if (last_followed_ < 0) {  // never given a path: nothing to resume
    order_ = order;
    order_.kind = OrderKind::kNone;
    return ArrivalReply{order.run, order.cause};
  }
  return follow_known(sim, last_followed_, order);
}

std::optional<ArrivalReply> BoatProxy::follow_known(sim::Simulation& sim, int k,
                                                    const Order& order) {
  const KnownPath& known = known_[static_cast<std::size_t>(k)];
  order_ = order;
  order_.kind = OrderKind::kPath;
  following_ = k;
  last_followed_ = k;
  origin_.clear();
  if (known.next >= known.points.size()) {
    order_.kind = OrderKind::kNone;
    following_ = -1;
    hold_here(sim);
    return ArrivalReply{order.run, order.cause};
  }
  std::vector<Vec2> waypoints;
  const Vec2 here = sim.kinematics(boat_.value).position_m.head<2>();
  const Vec2& first = known.points[known.next];
  if (auto leg = planner_->plan(here, first); leg && leg->size() > 1) {
    for (std::size_t i = 0; i + 1 < leg->size(); ++i) {
      waypoints.push_back((*leg)[i]);
      origin_.push_back(-1);
    }
  }
  for (std::size_t i = known.next; i < known.points.size(); ++i) {
    waypoints.push_back(known.points[i]);
    origin_.push_back(static_cast<int>(i));
  }
  std::optional<double> speed;
  if (config_.speed_mps > 0.0) speed = config_.speed_mps;
  destination_ = waypoints.back();
  sim.follow_path(boat_.value, std::move(waypoints), speed, config_.arrival_radius_m);
  return std::nullopt;
}

void BoatProxy::go_to(sim::Simulation& sim, const Order& order, const Vec2& point) {
  if (lost_) return;
  order_ = order;
  order_.kind = OrderKind::kGoto;
  following_ = -1;
  origin_.clear();
  const Vec2 here = sim.kinematics(boat_.value).position_m.head<2>();
  std::vector<Vec2> waypoints{point};
  if (auto leg = planner_->plan(here, point)) waypoints = *leg;
  origin_.assign(waypoints.size(), -1);
  std::optional<double> speed;
  if (config_.speed_mps > 0.0) speed = config_.speed_mps;
  destination_ = waypoints.back();
  sim.follow_path(boat_.value, std::move(waypoints), speed, config_.arrival_radius_m);
}

void BoatProxy::station_keep(sim::Simulation& sim, const Order& order, const Vec2& point,
                             std::optional<double> radius_m) {
  if (lost_) return;
  order_ = order;
  order_.kind = OrderKind::kStation;
  following_ = -1;
  origin_.clear();
  sim.station_keep(boat_.value, point, radius_m);
}

void BoatProxy::stop(sim::Simulation& sim, const Order& order) {
  if (lost_) return;
  order_ = order;
  order_.kind = OrderKind::kStopped;
  following_ = -1;  // the known path keeps its progress; resume() continues it
  origin_.clear();
  hold_here(sim);
}

void BoatProxy::hold_here(sim::Simulation& sim) {
  if (lost_) return;
  if (sim.battery(boat_.value).empty()) {  // nothing left to hold with
    sim.stop(boat_.value);
    return;
  }
  sim.station_keep(boat_.value, sim.kinematics(boat_.value).position_m.head<2>(),
                   config_.hold_radius_m);
}

void BoatProxy::hold_at_arrival(sim::Simulation& sim) {
  if (lost_) return;
  if (!destination_ || sim.battery(boat_.value).empty()) {
    hold_here(sim);
    return;
  }
  sim.station_keep(boat_.value, *destination_, config_.hold_radius_m);
}

int BoatProxy::on_waypoint_reached(int index) {
  if (index < 0 || static_cast<std::size_t>(index) >= origin_.size()) return -1;
  const int origin = origin_[static_cast<std::size_t>(index)];
  if (origin < 0 || following_ < 0) return -1;
  KnownPath& known = known_[static_cast<std::size_t>(following_)];
  known.next = std::max(known.next, static_cast<std::size_t>(origin) + 1);
  return locations_->find(known.points[static_cast<std::size_t>(origin)]);
}

std::optional<ArrivalReply> BoatProxy::on_arrival() {
  if (order_.kind != OrderKind::kPath && order_.kind != OrderKind::kGoto) return std::nullopt;
  order_.kind = OrderKind::kNone;
  following_ = -1;
  origin_.clear();
  return ArrivalReply{order_.run, order_.cause};
}

std::optional<ArrivalReply> BoatProxy::on_failure() {
  if (order_.kind != OrderKind::kPath && order_.kind != OrderKind::kGoto) return std::nullopt;
  const ArrivalReply reply{order_.run, order_.cause};
  order_.kind = OrderKind::kStopped;
  following_ = -1;
  origin_.clear();
  return reply;
}

std::optional<ArrivalReply> BoatProxy::on_lost() {
  std::optional<ArrivalReply> reply;
  if (order_.kind == OrderKind::kPath || order_.kind == OrderKind::kGoto) {
    reply = ArrivalReply{order_.run, order_.cause};
  }
  lost_ = true;
  order_.kind = OrderKind::kNone;
  following_ = -1;
  origin_.clear();
  return reply;
}

int BoatProxy::locations_left(const std::vector<int>& visit_counts) const {
  if (last_followed_ < 0) return 0;
  const KnownPath& k = known_[static_cast<std::size_t>(last_followed_)];
  int n = 0;
  for (std::size_t i = k.next; i < k.points.size(); ++i) {
    const int loc = locations_->find(k.points[i]);
    if (loc >= 0 && visit_counts.at(static_cast<std::size_t>(loc)) == 0) ++n;
  }
  return n;
}

std::optional<Vec2> BoatProxy::last_path_end() const {
  if (last_followed_ < 0) return std::nullopt;
  const KnownPath& k = known_[static_cast<std::size_t>(last_followed_)];
  if (k.points.empty()) return std::nullopt;
  return k.points.back();
}

}  // namespace flotilla::mission

// One boat's proxy (thesis ch. 4): carries out the plan's orders on the boat's controller and
// remembers every path it was given and how far along it got, so a path that an interrupt stopped
// or replaced resumes at its first unreached waypoint. It also turns what the boat did (waypoints,
// arrivals) into visits and replies.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/geometry.h"
#include "engine/mission/mission_ids.h"
#include "engine/planning/path_planner.h"
#include "engine/sim/simulation.h"
#include "engine/spn/token.h"

namespace flotilla::mission {

enum class OrderKind { kNone, kPath, kGoto, kStation, kStopped };

// Who gave the boat its current order: the plan run, the output event it answers, and the plan and
// place that sent it (for the boat's mission state).
struct Order {
  OrderKind kind = OrderKind::kNone;
  RunIndex run;
  spn::OutputId cause = 0;
  std::string plan;
  std::string place;
};

// A finished path or goto: the reply the plan run is owed.
struct ArrivalReply {
  RunIndex run;
  spn::OutputId cause = 0;
};

// Maps a waypoint to the mission location it is (exact positions: paths are built from them).
class LocationIndex {
 public:
  explicit LocationIndex(std::vector<Vec2> positions) : positions_(std::move(positions)) {}
  int find(const Vec2& p) const;  // -1 when p is no location
  const std::vector<Vec2>& positions() const { return positions_; }

 private:
  std::vector<Vec2> positions_;
};

struct ProxyConfig {
  double speed_mps = 0.0;         // 0: the model's cruise speed
  double arrival_radius_m = 3.0;  // waypoint acceptance radius
  double hold_radius_m = 5.0;     // a waiting boat holds station within this radius
};

class BoatProxy {
 public:
  BoatProxy(BoatIndex boat, const planning::PathPlanner& planner, const LocationIndex& locations,
            ProxyConfig config);

  BoatIndex boat() const { return boat_; }
  const Order& order() const { return order_; }

  // --- Orders (the boat is commanded at once). An order that is already done (a path whose every
  // waypoint was reached) returns its reply at once.
  std::optional<ArrivalReply> execute_path(sim::Simulation& sim, const Order& order,
                                           const std::vector<Vec2>& path);
  std::optional<ArrivalReply> resume(sim::Simulation& sim, const Order& order);
  void go_to(sim::Simulation& sim, const Order& order, const Vec2& point);
  void station_keep(sim::Simulation& sim, const Order& order, const Vec2& point,
                    std::optional<double> radius_m);
  // Stops following its order and holds station where it is (a waiting boat does not drift).
  void stop(sim::Simulation& sim, const Order& order);
  // Holds station where it is without taking a new order.
  void hold_here(sim::Simulation& sim);
  // After an arrival, until the next order: holds station at the point it was sent to (the end of
  // its path or goto, which the planner kept clear of the shores), not where its way carried it.
  void hold_at_arrival(sim::Simulation& sim);

  // --- What the boat did (its simulation events, in order).
  // A waypoint of the followed list was reached: the location it is, if any (-1 otherwise).
  int on_waypoint_reached(int index);
  // The followed path or goto ended: the reply owed, if any.
  std::optional<ArrivalReply> on_arrival();
  // The boat can no longer move (its battery is empty): the reply owed for the path or goto it
  // was on, if any (a ProxyPathFailed); the path's progress is kept.
  std::optional<ArrivalReply> on_failure();
  // The boat is out of the mission for good (it capsized or ran aground): the reply owed for the
  // path or goto it was on, if any (a ProxyPathFailed). From then on every order is ignored: the
  // boat gets no command.
  std::optional<ArrivalReply> on_lost();
  bool lost() const { return lost_; }

  // Where the last path order ends (its final waypoint); empty when it never had one.
  std::optional<Vec2> last_path_end() const;
  // Mission locations on the last path it was given that it has not reached yet and nobody has
  // visited (`visit_counts` by mission location): its tour is done when this is 0.
  int locations_left(const std::vector<int>& visit_counts) const;

 private:
  struct KnownPath {
    std::vector<Vec2> points;
    std::size_t next = 0;  // first waypoint not reached yet
  };
  // Follows known path `k` from its next waypoint, with a connecting leg planned from where the
  // boat is; the reply at once when nothing is left.
  std::optional<ArrivalReply> follow_known(sim::Simulation& sim, int k, const Order& order);

  BoatIndex boat_;
  const planning::PathPlanner* planner_;
  const LocationIndex* locations_;
  ProxyConfig config_;
  Order order_;
  std::vector<KnownPath> known_;
  int following_ = -1;       // known path being followed (-1: a goto, a hold or nothing)
  int last_followed_ = -1;   // the known path the last path order followed (for resume)
  std::vector<int> origin_;  // per waypoint of the followed list: index in the known path, or -1
  bool lost_ = false;        // capsized or aground: out of the mission, takes no order
  std::optional<Vec2> destination_;  // where the last path or goto order ends
};

}  // namespace flotilla::mission

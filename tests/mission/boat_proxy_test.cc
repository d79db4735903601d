// The boat proxy on a simulated boat: a path stopped half-way resumes at its first unreached
// waypoint (through a connecting leg), an order given again is not restarted from the beginning,
// waypoints that are locations count as visits, and a finished path answers at once. A lost boat
// (capsized, aground) answers its path's reply once and takes no order after.
#include "engine/mission/boat_proxy.h"

#include <gtest/gtest.h>

#include "tests/sim/sim_fixtures.h"

namespace flotilla::mission {
namespace {

using sim::testing::default_models;
using sim::testing::open_scenario;
using sim::testing::run_for;

struct ProxyFixture {
  ProxyFixture()
      : scenario(open_scenario(1, world::Fidelity::kPlanar, 600.0)),
        sim(scenario, default_models(scenario)),
        planner(scenario.world),
        locations({{40.0, 0.0}, {80.0, 0.0}, {120.0, 0.0}}),
        proxy(BoatIndex{0}, planner, locations, ProxyConfig{1.5, 3.0}) {}
  // Steps until the boat's path or goto ends, feeding its events to the proxy; returns the
  // locations it visited and sets `reply`.
  std::vector<int> follow(double max_s, std::optional<ArrivalReply>& reply) {
    std::vector<int> visited;
    const auto ticks = static_cast<sim::Tick>(max_s / sim.dt_s());
    for (sim::Tick i = 0; i < ticks && !reply; ++i) {
      sim.step();
      for (const sim::SimEvent& e : sim.last_events()) {
        if (e.kind == sim::SimEventKind::kWaypointReached) {
          if (int loc = proxy.on_waypoint_reached(e.as<sim::WaypointReached>().index); loc >= 0) {
            visited.push_back(loc);
          }
        } else if (e.kind == sim::SimEventKind::kPathCompleted) {
          reply = proxy.on_arrival();
        }
      }
    }
    return visited;
  }
  world::ScenarioSpec scenario;
  sim::Simulation sim;
  planning::PathPlanner planner;
  LocationIndex locations;
  BoatProxy proxy;
};

TEST(BoatProxy, StoppedPathResumesAtTheFirstUnreachedWaypoint) {
  ProxyFixture f;
  const std::vector<Vec2> path = {{40.0, 0.0}, {80.0, 0.0}, {120.0, 0.0}};
  const Order order{OrderKind::kPath, 0, 7, "clv", "execute"};
  EXPECT_FALSE(f.proxy.execute_path(f.sim, order, path).has_value());
  // Run until the first location is visited, then stop (an interrupt).
  std::vector<int> visited;
  for (int i = 0; i < 4000 && visited.empty(); ++i) {
    f.sim.step();
    for (const sim::SimEvent& e : f.sim.last_events()) {
      if (e.kind == sim::SimEventKind::kWaypointReached) {
        if (int loc = f.proxy.on_waypoint_reached(e.as<sim::WaypointReached>().index); loc >= 0) {
          visited.push_back(loc);
        }
      }
    }
  }
  ASSERT_EQ(visited, std::vector<int>{0});
  f.proxy.stop(f.sim, Order{OrderKind::kStopped, kMainRun, 8, "clv", "stopped"});
  run_for(f.sim, 5.0);
  EXPECT_EQ(f.sim.controller(0).mode(), sim::ControlMode::kStationKeep);  // holds where it stopped
  EXPECT_TRUE(f.proxy.last_path_end().has_value());

  // Go somewhere else (an assembly point off the path), then get the same path again.
  f.proxy.go_to(f.sim, Order{OrderKind::kGoto, RunIndex{1}, 9, "assemble", "go"}, Vec2(60.0, 40.0));
  std::optional<ArrivalReply> reply;
  f.follow(120.0, reply);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->run, RunIndex{1});
  EXPECT_EQ(reply->cause, 9u);

  reply.reset();
  const Order again{OrderKind::kPath, 0, 10, "clv", "execute"};
  EXPECT_FALSE(f.proxy.execute_path(f.sim, again, path).has_value());
  const std::vector<int> rest = f.follow(300.0, reply);
  EXPECT_EQ(rest, (std::vector<int>{1, 2})) << "location 0 must not be visited twice";
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->cause, 10u);

  // Given once more, the finished path answers at once and the boat stays put.
  const auto done =
      f.proxy.execute_path(f.sim, Order{OrderKind::kPath, kMainRun, 11, "clv", "execute"}, path);
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->cause, 11u);
}

TEST(BoatProxy, ResumeWithoutAPathAnswersAtOnce) {
  ProxyFixture f;
  const auto r = f.proxy.resume(f.sim, Order{OrderKind::kPath, RunIndex{2}, 3, "traverse", "go"});
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->run, RunIndex{2});
  EXPECT_EQ(f.sim.controller(0).mode(), sim::ControlMode::kIdle);
}

TEST(LocationIndex, FindsExactPositionsOnly) {
  const LocationIndex index({{1.0, 2.0}, {3.0, 4.0}});
  EXPECT_EQ(index.find(Vec2(3.0, 4.0)), 1);
  EXPECT_EQ(index.find(Vec2(3.0, 4.0001)), -1);
}

TEST(BoatProxy, ALostBoatOwesItsPathOnceAndTakesNoOrderAfter) {
  ProxyFixture f;
  const Order order{OrderKind::kPath, 0, 7, "clv", "execute"};
  EXPECT_FALSE(f.proxy.execute_path(f.sim, order, {{40.0, 0.0}, {80.0, 0.0}}).has_value());
  run_for(f.sim, 2.0);
  const std::optional<ArrivalReply> owed = f.proxy.on_lost();
  ASSERT_TRUE(owed.has_value());
  EXPECT_EQ(owed->cause, 7u);
  EXPECT_TRUE(f.proxy.lost());
  EXPECT_FALSE(f.proxy.on_lost().has_value()) << "owed once";
  // Every later order is ignored: no command reaches the boat.
  f.sim.stop(0);
  run_for(f.sim, 0.1);
  EXPECT_FALSE(f.proxy.execute_path(f.sim, order, {{120.0, 0.0}}).has_value());
  EXPECT_FALSE(f.proxy.resume(f.sim, order).has_value());
  f.proxy.go_to(f.sim, Order{OrderKind::kGoto, 0, 8, "clv", "go"}, Vec2(60.0, 40.0));
  f.proxy.station_keep(f.sim, Order{OrderKind::kStation, 0, 9, "clv", "hold"}, Vec2(0, 0), {});
  f.proxy.stop(f.sim, Order{OrderKind::kStopped, 0, 10, "clv", "stop"});
  f.proxy.hold_here(f.sim);
  f.sim.step();
  EXPECT_EQ(f.sim.controller(0).mode(), sim::ControlMode::kIdle);
  EXPECT_EQ(f.proxy.order().kind, OrderKind::kNone);
}

}  // namespace
}  // namespace flotilla::mission

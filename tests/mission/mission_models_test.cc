// Issue 10, the standard baseline: every execution model completes the shipped lake scenario over
// a few seeds (the full sweep is in notes/baseline.md), the standard model with a dangerous area
// resumes when at most one boat is left inside (thesis 707), a boat that cannot reach a station is
// a located outcome, and the boats that wait (after an abort, or arrived with no next order) hold
// station instead of drifting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "tests/mission/mission_test_util.h"
#include "tests/support/source_paths.h"

namespace flotilla::mission {
namespace {

using testing::data_path;

std::string world_path(const std::string& name) {
  return test_support::source_dir() + "/worlds/" + name;
}

RunOverrides planar(std::uint64_t seed) {
  RunOverrides o;
  o.seed = seed;
  o.fidelity = world::Fidelity::kPlanar;
  return o;
}

class EveryModelCompletes : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryModelCompletes, OnTheLakeOverSeeds) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ScenarioRun run(world_path(GetParam()), planar(seed));
    const sim::EndReason end = run.run_to_end();
    const MissionStats s = run.mission()->stats();
    EXPECT_EQ(end.text(), "plan_completed") << GetParam() << " seed " << seed;
    EXPECT_TRUE(s.plan_completed) << GetParam() << " seed " << seed;
    EXPECT_TRUE(s.completion_time_s.has_value());
    EXPECT_EQ(s.locations_visited, s.locations) << GetParam() << " seed " << seed;
    EXPECT_TRUE(s.stranded_boats.empty());
    EXPECT_EQ(s.alarms, 1) << GetParam() << " seed " << seed;
    EXPECT_EQ(s.recharges, s.pullouts_begun) << "every boat pulled out had its battery swapped";
  }
}

INSTANTIATE_TEST_SUITE_P(Lake, EveryModelCompletes,
                         ::testing::Values("clv_lake.yaml", "clv_lake_standard.yaml",
                                           "clv_lake_interrupt_reassign.yaml",
                                           "clv_lake_standard_reassign.yaml"));

// Where each battery swap happened: the name of the station nearest to the boat then.
class SwapWatch : public sim::StepObserver {
 public:
  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& events) override {
    for (const sim::SimEvent& e : events) {
      if (e.kind != sim::SimEventKind::kBatteryRecharged) continue;
      const Vec2 here = sim.kinematics(e.boat).position_m.head<2>();
      std::string best;
      double best_d = 1e18;
      for (const world::NamedPoint& st : sim.scenario().world.recharge_stations) {
        const double d = (st.position_m - here).norm();
        if (d < best_d) {
          best_d = d;
          best = st.name;
        }
      }
      swaps.push_back(sim.boat_name(e.boat) + "@" + best);
      max_distance_m = std::max(max_distance_m, best_d);
    }
  }
  std::vector<std::string> swaps;
  double max_distance_m = 0.0;
};

TEST(MissionModels, TheStandardRechargeGoesToTheStationTheInterruptModelPicks) {
  // Two docks (west and east): charlie starts low on the east side, bravo on the west side.
  std::vector<std::vector<std::string>> swaps;
  for (const char* name : {"clv_lake.yaml", "clv_lake_standard.yaml"}) {
    ScenarioRun run(world_path(name), planar(1));
    SwapWatch watch;
    run.add_observer(&watch);
    run.run_to_end();
    ASSERT_TRUE(run.mission()->plan_completed()) << name;
    EXPECT_LT(watch.max_distance_m, 10.0) << name << ": every swap happens at a dock";
    swaps.push_back(watch.swaps);
  }
  ASSERT_FALSE(swaps[0].empty());
  std::sort(swaps[0].begin(), swaps[0].end());
  std::sort(swaps[1].begin(), swaps[1].end());
  EXPECT_EQ(swaps[0], swaps[1]) << "the same boats swap at the same docks in both models";
  EXPECT_NE(std::find(swaps[1].begin(), swaps[1].end(), "charlie@east_dock"), swaps[1].end());
}

// How many boats were inside the area when each dangerous-area incident ended.
class InsideAtEnd : public sim::StepObserver {
 public:
  explicit InsideAtEnd(Polygon area) : area_(std::move(area)) {}
  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& /*events*/) override {
    for (const sim::MissionRecord& r : sim.last_mission_records()) {
      const auto* end = r.get_if<sim::IncidentEnd>();
      if (!end || end->incident != sim::IncidentKind::kDangerousArea) continue;
      int n = 0;
      for (int b = 0; b < sim.boat_count(); ++b) {
        n += contains(area_, Vec2(sim.kinematics(b).position_m.head<2>())) ? 1 : 0;
      }
      inside.push_back(n);
    }
  }
  std::vector<int> inside;

 private:
  Polygon area_;
};

TEST(MissionModels, StandardDangerousAreaResumesWhenAtMostOneBoatIsInside) {
  ScenarioRun run(data_path("strait_danger_standard.yaml"));
  Polygon reeds;
  for (const auto& a : run.simulation().scenario().world.areas) {
    if (a.name == "reeds") reeds = a.polygon;
  }
  InsideAtEnd watch(reeds);
  run.add_observer(&watch);
  const sim::EndReason end = run.run_to_end();
  const MissionStats s = run.mission()->stats();
  // Without boat-boat avoidance alpha then orbited a waypoint on this seed until its battery was
  // empty (a controller orbit, see StandardDangerousAreaVisitsEveryLocation below): the
  // run ended stranded with 7 of 9 visited. With avoidance (docs/physics.md, "Collision
  // avoidance", on by default) the boats meet differently and the plan completes at 207 s.
  // (Seeds 1 and 2 complete but restart once with 2 boats inside: not analysed, notes/tables.md.)
  ASSERT_TRUE(run.mission()->plan_completed())
      << end.text() << " at " << run.simulation().time_s() << " s";
  EXPECT_GE(s.danger_incidents, 1);
  ASSERT_EQ(s.inside_at_intervention.size(), static_cast<std::size_t>(s.danger_incidents));
  EXPECT_GE(s.inside_at_intervention.front(), 2);
  EXPECT_GE(s.max_inside, s.inside_at_intervention.front());
  EXPECT_GE(s.plan_starts, 2);
  EXPECT_GT(s.clicks_by_action.at("abort_plan"), 0);
  // The traversal ends (and the plan restarts) once at most one boat is left inside (707).
  ASSERT_FALSE(watch.inside.empty());
  for (int n : watch.inside) EXPECT_LE(n, 1);
}

TEST(MissionModels, ABoatThatCannotReachAStationEndsTheRunStranded) {
  ScenarioRun run(data_path("lake_stranded.yaml"), planar(1));
  const sim::EndReason end = run.run_to_end();
  const MissionStats s = run.mission()->stats();
  EXPECT_EQ(end.kind, sim::EndKind::kStranded);
  EXPECT_EQ(end.text().rfind("stranded: charlie at (", 0), 0u) << end.text();
  EXPECT_NE(end.text().find("m from the nearest station"), std::string::npos) << end.text();
  EXPECT_LT(run.simulation().time_s(), run.simulation().scenario().sim.duration_s)
      << "never a silent hang to the duration";
  EXPECT_FALSE(s.plan_completed);
  EXPECT_FALSE(s.completion_time_s.has_value());
  EXPECT_EQ(s.stranded_boats, std::vector<std::string>{"charlie"});
}

TEST(MissionModels, BoatsWaitingAfterAnAbortHoldStation) {
  // Standard model, seed 2: while a boat recharges the others wait; none may drift away.
  ScenarioRun run(world_path("clv_lake_standard.yaml"), planar(2));
  sim::Simulation& sim = run.simulation();
  double worst_drift_m = 0.0;
  std::vector<std::optional<Vec2>> held(static_cast<std::size_t>(sim.boat_count()));
  while (!run.finished()) {
    run.step();
    for (int b = 0; b < sim.boat_count(); ++b) {
      const MissionRun& m = *run.mission();
      const bool waiting = m.proxy(BoatIndex{b}).order().kind == OrderKind::kStopped;
      const Vec2 here = sim.kinematics(b).position_m.head<2>();
      auto& h = held[static_cast<std::size_t>(b)];
      if (!waiting) {
        h.reset();
        continue;
      }
      if (!h) h = here;
      worst_drift_m = std::max(worst_drift_m, (here - *h).norm());
    }
  }
  EXPECT_LT(worst_drift_m, 15.0) << "a waiting boat drifted " << worst_drift_m << " m";
}

TEST(MissionModels, BoatsThatArrivedHoldStationUntilTheirNextOrder) {
  // Interrupt model, seed 18: alpha's tour is done at 270 s, the run ends at 493 s. It used to stop
  // with its motors off and drift onto the shore (27 contacts from 421 s). Now every boat with no
  // order holds station at the point it was sent to.
  ScenarioRun run(world_path("clv_lake.yaml"), planar(18));
  sim::Simulation& sim = run.simulation();
  double worst_m = 0.0;
  double held_s = 0.0;
  int shore_contacts = 0;
  while (!run.finished()) {
    run.step();
    for (const sim::SimEvent& e : sim.last_events()) {
      shore_contacts += e.kind == sim::SimEventKind::kCollisionShore;
    }
    for (int b = 0; b < sim.boat_count(); ++b) {
      if (run.mission()->proxy(BoatIndex{b}).order().kind != OrderKind::kNone) continue;
      ASSERT_EQ(sim.controller(b).mode(), sim::ControlMode::kStationKeep)
          << sim.boat_name(b) << " at " << sim.time_s() << " s";
      const Vec2 here = sim.kinematics(b).position_m.head<2>();
      worst_m = std::max(worst_m, (here - sim.controller(b).target()).norm());
      held_s += sim.dt_s();
    }
  }
  EXPECT_GT(held_s, 200.0) << "alpha waits from 270 s to the end";
  std::printf("  arrived boats held %.0f boat-s, worst %.1f m from their points\n", held_s,
              worst_m);
  EXPECT_LT(worst_m, 15.0) << "as a waiting boat after an abort (above)";
  EXPECT_EQ(shore_contacts, 0);
}

// Once a known bug (notes/tables.md): on strait_danger_standard's own seed 5, alpha orbited its
// waypoint (219, 30) at ~2 m/s and 4-5 m radius, never within the 3 m arrival radius, until its
// battery was empty, so 7 of the 9 locations were visited. With boat-boat avoidance the boats
// meet differently and every location is visited with either path follower (plan completed at
// 222 s with velocity_vector, 188 s with pivot_turns); the orbit itself is what pivot_turns'
// point-inside-the-turning-circle rule addresses (tests/sim/guidance_test.cc).
TEST(MissionModels, StandardDangerousAreaVisitsEveryLocation) {
  ScenarioRun run(data_path("strait_danger_standard.yaml"));
  run.run_to_end();
  const MissionStats s = run.mission()->stats();
  EXPECT_EQ(s.locations_visited, s.locations);
}

// The measurement of notes/baseline.md, not part of the suite (it takes minutes):
//   FLOTILLA_SWEEP_SEEDS=30 FLOTILLA_SWEEP_FIDELITY=planar build/ci/tests/mission/mission_tests
//     --gtest_also_run_disabled_tests --gtest_filter='*DISABLED_CompletionSweep*'
// prints, per lake scenario, how many seeds completed and the end reason of each that did not.
TEST(MissionModels, DISABLED_CompletionSweep) {
  const char* seeds_env = std::getenv("FLOTILLA_SWEEP_SEEDS");
  const char* fidelity_env = std::getenv("FLOTILLA_SWEEP_FIDELITY");
  const char* scenarios_env = std::getenv("FLOTILLA_SWEEP_SCENARIOS");
  const int seeds = seeds_env ? std::atoi(seeds_env) : 30;
  const bool full = fidelity_env && std::string(fidelity_env) == "full";
  std::vector<std::string> scenarios = {world_path("clv_lake.yaml"),
                                        world_path("clv_lake_standard.yaml"),
                                        world_path("clv_lake_interrupt_reassign.yaml"),
                                        world_path("clv_lake_standard_reassign.yaml")};
  if (scenarios_env) {  // space-separated paths
    scenarios.clear();
    std::string all = scenarios_env;
    std::size_t at = 0;
    while (at < all.size()) {
      const std::size_t end = std::min(all.find(' ', at), all.size());
      if (end > at) scenarios.push_back(all.substr(at, end - at));
      at = end + 1;
    }
  }
  for (const std::string& scenario : scenarios) {
    int completed = 0;
    std::string failures;
    double time_sum = 0.0;
    int recharges = 0, pullouts = 0, alarms = 0, clicks = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      RunOverrides o;
      o.seed = static_cast<std::uint64_t>(seed);
      o.fidelity = full ? world::Fidelity::kFull : world::Fidelity::kPlanar;
      ScenarioRun run(scenario, o);
      const sim::EndReason end = run.run_to_end();
      const MissionStats s = run.mission()->stats();
      if (end.kind == sim::EndKind::kPlanCompleted) {
        ++completed;
        time_sum += s.completion_time_s.value_or(0.0);
      } else {
        failures += " seed ";  // piece by piece: GCC PR 105651
        failures += std::to_string(seed);
        failures += ": ";
        failures += end.text();
        failures += " (";
        failures += std::to_string(s.locations_visited);
        failures += "/";
        failures += std::to_string(s.locations);
        failures += " visited);";
      }
      recharges += s.recharges;
      pullouts += s.pullouts_begun;
      alarms += s.alarms;
      clicks += s.operator_clicks;
    }
    std::printf(
        "%s %s: %d/%d completed, mean completion %.1f s, per run: %.2f recharges, %.2f "
        "pull-outs, %.2f alarms, %.1f clicks.%s\n",
        scenario.c_str(), full ? "full" : "planar", completed, seeds,
        completed ? time_sum / completed : 0.0, static_cast<double>(recharges) / seeds,
        static_cast<double>(pullouts) / seeds, static_cast<double>(alarms) / seeds,
        static_cast<double>(clicks) / seeds, failures.c_str());
    EXPECT_EQ(completed, seeds) << scenario;
  }
}

}  // namespace
}  // namespace flotilla::mission

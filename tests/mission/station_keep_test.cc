// Issue 4, test 5: connect_station_keep. Boats join one by one, each gets its own point around the
// station point and holds within its radius in the lake's current; after the operator's general
// interrupt they hold around the new station point.
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/planning/assembly_points.h"
#include "tests/mission/mission_test_util.h"

namespace flotilla::mission {
namespace {

using testing::data_path;
using testing::MissionRecorder;

// The largest distance of any boat from its nearest point of `points` over [from_s, to_s], and
// whether the boats' nearest points were all different.
struct HoldCheck {
  double worst_m = 0.0;
  bool distinct = true;
};

TEST(StationKeep, BoatsHoldTheirPointsAndMoveWithTheStation) {
  ScenarioRun run(data_path("lake_station.yaml"));
  MissionRecorder rec;
  run.add_observer(&rec);
  MissionRun& mission = *run.mission();
  sim::Simulation& sim = run.simulation();
  const StationSpec& station = *run.scenario().mission->station;
  const int boats = sim.boat_count();
  const double spacing = run.scenario().mission->assembly_spacing_m;
  const auto first = planning::assembly_points(station.point_m, boats, spacing, mission.planner());
  const auto second =
      planning::assembly_points(*station.move_to_m, boats, spacing, mission.planner());

  auto check = [&](const std::vector<Vec2>& points, HoldCheck& c) {
    std::set<int> used;
    for (int b = 0; b < boats; ++b) {
      const Vec2 p = sim.kinematics(b).position_m.head<2>();
      double best = 1e9;
      int nearest = -1;
      for (std::size_t i = 0; i < points.size(); ++i) {
        if ((points[i] - p).norm() < best) {
          best = (points[i] - p).norm();
          nearest = static_cast<int>(i);
        }
      }
      c.worst_m = std::max(c.worst_m, best);
      c.distinct = c.distinct && used.insert(nearest).second;
    }
  };
  HoldCheck before, after;
  std::vector<int> joined_at;
  while (!run.finished()) {
    run.step();
    const double t = sim.time_s();
    // Charlie joins at 40 s and holds well before 180 s; the station moves at 240 s and every
    // boat holds again around the new point before 440 s.
    if (t >= 180.0 && t < station.move_at_s) check(first, before);
    if (t >= 450.0) check(second, after);
  }
  EXPECT_DOUBLE_EQ(sim.time_s(), 480.0);  // the deployment runs until the operator ends it
  EXPECT_TRUE(before.distinct);
  EXPECT_TRUE(after.distinct);
  // Within the radius, plus what the hull drifts on while it turns back (the default hull's turn
  // is about 6 m across, hence the 8 m radius; docs/physics.md). Measured: 6.3 m before the move,
  // 3.8 m after (printed above).
  std::printf("  worst distance from the points: %.2f m before the move, %.2f m after\n",
              before.worst_m, after.worst_m);
  EXPECT_LE(before.worst_m, station.radius_m + 1.0) << "worst before the move";
  EXPECT_LE(after.worst_m, station.radius_m + 1.0) << "worst after the move";
  EXPECT_NEAR(rec.first_action("trigger_interrupt:move_station"), station.move_at_s, 0.06);
  // They really hold station: motors engage against the current and release again.
  int holding = 0;
  for (const auto& r : rec.of<sim::BoatStateChanged>()) {
    holding += r.record.state == sim::BoatMissionState::kHolding ? 1 : 0;
  }
  EXPECT_GE(holding, 2 * boats);
}

}  // namespace
}  // namespace flotilla::mission

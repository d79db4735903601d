// Test 6: over a long straight run, every interval's used charge / (K * distance) lies in
// [0.9, 1.1], and the ratios average to 1 within 1 %. Distance is measured independently from the
// physics state at every tick.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/sim/simulation.h"
#include "tests/sim/sim_fixtures.h"

namespace flotilla::sim {
namespace {

TEST(BatteryInTheLoop, UsedChargeFollowsDistanceWithinNoise) {
  model::BoatModel m = model::default_boat_model();
  m.battery.capacity = 1e6;  // never runs out here
  m.battery.units_per_m = 0.05;
  m.battery.interval_s = 1.0;
  world::ScenarioSpec s = testing::open_scenario(1, world::Fidelity::kPlanar, 4000.0);
  s.boats[0].position_m = {-1900.0, 0.0};
  Simulation sim(s, testing::default_models(s, m));
  sim.follow_path(0, {{1900.0, 0.0}}, 1.5);
  const double K = m.battery.units_per_m;
  Vec2 last = sim.kinematics(0).position_m.head<2>();
  double measured = 0.0;
  long seen = 0;
  double sum_ratio = 0.0;
  int checked = 0;
  const Tick ticks = static_cast<Tick>(900.0 / sim.dt_s());
  for (Tick i = 0; i < ticks; ++i) {
    sim.step();
    const Vec2 p = sim.kinematics(0).position_m.head<2>();
    measured += (p - last).norm();
    last = p;
    const Battery& b = sim.battery(0);
    if (b.interval_count() != seen) {
      seen = b.interval_count();
      // The battery closes its interval at a control tick; our independent sum covers the same
      // span up to the one physics tick after it.
      if (measured > 0.5) {  // skip the first seconds of acceleration from rest
        const double ratio = b.last_interval().used / (K * measured);
        EXPECT_GE(ratio, 0.9 - 0.005) << "interval " << seen;
        EXPECT_LE(ratio, 1.1 + 0.005) << "interval " << seen;
        sum_ratio += ratio;
        ++checked;
      }
      measured = 0.0;
    }
  }
  ASSERT_GT(checked, 800);
  EXPECT_NEAR(sum_ratio / checked, 1.0, 0.01);
}

}  // namespace
}  // namespace flotilla::sim

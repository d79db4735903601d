// Battery models: the thesis' distance formula exactly, thresholds, energy model, recharge.
#include "engine/sim/battery.h"

#include <gtest/gtest.h>

namespace flotilla::sim {
namespace {

model::BatteryParams distance_params() {
  model::BatteryParams p;
  p.kind = model::BatteryModelKind::kDistance;
  p.capacity = 100.0;
  p.units_per_m = 0.05;
  p.interval_s = 1.0;
  p.noise = 0.1;
  p.low_fraction = 0.3;
  p.critical_fraction = 0.15;
  return p;
}

TEST(Battery, DistanceModelIsTheThesisFormula) {
  // Updates every 0.05 s, tau = 1 s: one interval per 20 updates, R from the battery's own stream.
  Battery b(distance_params(), 1.0, 0.05, RngStream(42, "battery/a"));
  RngStream mirror(42, "battery/a");
  std::vector<BatteryEvent> ev;
  double expected = 100.0;
  for (int interval = 0; interval < 5; ++interval) {
    for (int i = 0; i < 20; ++i) {
      b.update(0.1, 0.0, ev);  // 2 m per interval
      if (i < 19) {
        EXPECT_DOUBLE_EQ(b.level(), expected) << "drains only at the end of tau";
      }
    }
    const double r = mirror.uniform(-0.1, 0.1);
    expected -= 0.05 * 2.0 * (1.0 + r);
    EXPECT_DOUBLE_EQ(b.level(), expected);
    EXPECT_NEAR(b.last_interval().distance_m, 2.0, 1e-12);
  }
  EXPECT_EQ(b.interval_count(), 5);
  EXPECT_TRUE(ev.empty());
}

TEST(Battery, ThresholdEventsFireOnceEach) {
  Battery b(distance_params(), 0.32, 1.0, RngStream(1));
  std::vector<BatteryEvent> ev;
  b.update(100.0, 0.0, ev);  // ~5 units: 32 -> ~27 (< 30 low)
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, BatteryEventKind::kLow);
  b.update(1.0, 0.0, ev);
  EXPECT_EQ(ev.size(), 1u);  // not again
  b.update(300.0, 0.0, ev);  // -> ~12 (< 15 critical)
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[1].kind, BatteryEventKind::kCritical);
  b.update(1000.0, 0.0, ev);
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[2].kind, BatteryEventKind::kEmpty);
  EXPECT_TRUE(b.empty());
  EXPECT_DOUBLE_EQ(b.level(), 0.0);
  b.recharge();
  EXPECT_DOUBLE_EQ(b.fraction(), 1.0);
  b.update(1500.0, 0.0, ev);  // re-armed: low fires again after a swap
  EXPECT_EQ(ev.back().kind, BatteryEventKind::kLow);
}

TEST(Battery, EnergyModelIntegratesPower) {
  model::BatteryParams p;
  p.kind = model::BatteryModelKind::kEnergy;
  p.capacity = 400.0;  // Wh
  p.hotel_load_w = 5.0;
  Battery b(p, 1.0, 0.5, RngStream(1));
  std::vector<BatteryEvent> ev;
  for (int i = 0; i < 7200; ++i) b.update(0.0, 295.0, ev);  // 1 h at 300 W total
  EXPECT_NEAR(b.energy_used_wh(), 300.0 * 1.0, 1e-9);
  EXPECT_NEAR(b.level(), 100.0, 1e-9);
  ASSERT_EQ(ev.size(), 1u);  // 25 % left: below the 30 % low threshold
  EXPECT_EQ(ev.back().kind, BatteryEventKind::kLow);
  for (int i = 0; i < 7200; ++i) b.update(0.0, 295.0, ev);
  EXPECT_DOUBLE_EQ(b.level(), 0.0);
  EXPECT_EQ(ev.back().kind, BatteryEventKind::kEmpty);
  // Empty: the fans draw nothing any more, only the hotel load is counted.
  const double before = b.energy_used_wh();
  b.update(0.0, 295.0, ev);
  EXPECT_NEAR(b.energy_used_wh() - before, 5.0 * 0.5 / 3600.0, 1e-12);
}

TEST(Battery, StartsBelowThresholdWithoutEvents) {
  Battery b(distance_params(), 0.1, 1.0, RngStream(1));
  std::vector<BatteryEvent> ev;
  b.update(1.0, 0.0, ev);
  EXPECT_TRUE(ev.empty());
}

}  // namespace
}  // namespace flotilla::sim

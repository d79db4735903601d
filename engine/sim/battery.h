// Battery models. The thesis' distance model exactly (section 5.4.1): every interval tau,
//   b(t + tau) = b(t) - K d(tau) (1 + R),  R ~ U(-noise, noise) from the battery's own RNG stream,
// and a physical energy model (fan electrical power + hotel load, in Wh). Low, critical and empty
// levels produce events; an empty battery powers nothing.
#pragma once

#include <vector>

#include "engine/core/rng.h"
#include "engine/core/state_hasher.h"
#include "engine/model/boat_model.h"

namespace flotilla::sim {

enum class BatteryEventKind { kLow, kCritical, kEmpty };

struct BatteryEvent {
  BatteryEventKind kind;
  double level = 0.0;  // battery units (distance model) or Wh (energy model)
};

// One closed interval of the distance model (for analysis and tests).
struct BatteryInterval {
  double distance_m = 0.0;
  double used = 0.0;  // K d (1 + R)
};

class Battery {
 public:
  // `update_period_s`: how often update() is called. The interval tau is rounded to a whole number
  // of update periods (at least one), so it never drifts.
  Battery(const model::BatteryParams& params, double initial_fraction, double update_period_s,
          RngStream rng);

  // One update: `distance_m` travelled and `electrical_power_w` drawn by the fans since the last.
  void update(double distance_m, double electrical_power_w, std::vector<BatteryEvent>& events);
  // A battery swap: back to `fraction` of capacity, thresholds armed again.
  void recharge(double fraction = 1.0);

  double level() const { return level_; }
  double fraction() const { return params_.capacity > 0.0 ? level_ / params_.capacity : 0.0; }
  bool empty() const { return level_ <= 0.0; }
  // Electrical energy drawn so far (fans + hotel), whatever the model, Wh.
  double energy_used_wh() const { return energy_used_wh_; }
  // The last closed interval of the distance model and how many have closed so far.
  const BatteryInterval& last_interval() const { return last_interval_; }
  long interval_count() const { return interval_count_; }
  const model::BatteryParams& params() const { return params_; }
  const RngStream& rng() const { return rng_; }
  // Everything above that changes during a run, for Simulation::state_hash().
  void append_state(StateHasher& out) const;

 private:
  void drain(double amount, std::vector<BatteryEvent>& events);

  model::BatteryParams params_;
  double period_s_;
  long updates_per_interval_;
  RngStream rng_;
  double level_;
  double energy_used_wh_ = 0.0;
  long updates_in_interval_ = 0;
  double interval_distance_m_ = 0.0;
  bool low_sent_ = false, critical_sent_ = false, empty_sent_ = false;
  BatteryInterval last_interval_;
  long interval_count_ = 0;
};

const char* to_string(BatteryEventKind k);

}  // namespace flotilla::sim

// Distance and energy battery models with threshold events.
#include "engine/sim/battery.h"

#include <algorithm>
#include <cmath>

namespace flotilla::sim {

Battery::Battery(const model::BatteryParams& params, double initial_fraction,
                 double update_period_s, RngStream rng)
    : params_(params),
      period_s_(update_period_s),
      updates_per_interval_(std::max(1L, std::lround(params.interval_s / update_period_s))),
      rng_(rng),
      level_(std::clamp(initial_fraction, 0.0, 1.0) * params.capacity) {
  // Thresholds already crossed at the start do not fire.
  low_sent_ = fraction() < params_.low_fraction;
  critical_sent_ = fraction() < params_.critical_fraction;
  empty_sent_ = empty();
}

void Battery::drain(double amount, std::vector<BatteryEvent>& events) {
  level_ = std::max(0.0, level_ - amount);
  const double f = fraction();
  if (!low_sent_ && f < params_.low_fraction) {
    low_sent_ = true;
    events.push_back({BatteryEventKind::kLow, level_});
  }
  if (!critical_sent_ && f < params_.critical_fraction) {
    critical_sent_ = true;
    events.push_back({BatteryEventKind::kCritical, level_});
  }
  if (!empty_sent_ && level_ <= 0.0) {
    empty_sent_ = true;
    events.push_back({BatteryEventKind::kEmpty, level_});
  }
}

void Battery::update(double distance_m, double electrical_power_w,
                     std::vector<BatteryEvent>& events) {
  const double power_w = (level_ > 0.0 ? electrical_power_w : 0.0) + params_.hotel_load_w;
  const double energy_wh = power_w * period_s_ / 3600.0;
  energy_used_wh_ += energy_wh;
  if (params_.kind == model::BatteryModelKind::kEnergy) {
    drain(energy_wh, events);
    return;
  }
  interval_distance_m_ += distance_m;
  if (++updates_in_interval_ < updates_per_interval_) return;
  const double r = rng_.uniform(-params_.noise, params_.noise);
  const double used = params_.units_per_m * interval_distance_m_ * (1.0 + r);
  last_interval_ = {interval_distance_m_, used};
  ++interval_count_;
  updates_in_interval_ = 0;
  interval_distance_m_ = 0.0;
  drain(used, events);
}

void Battery::recharge(double fraction) {
  level_ = std::clamp(fraction, 0.0, 1.0) * params_.capacity;
  low_sent_ = this->fraction() < params_.low_fraction;
  critical_sent_ = this->fraction() < params_.critical_fraction;
  empty_sent_ = empty();
}

const char* to_string(BatteryEventKind k) {
  switch (k) {
    case BatteryEventKind::kLow:
      return "BatteryLow";
    case BatteryEventKind::kCritical:
      return "BatteryCritical";
    case BatteryEventKind::kEmpty:
      return "BatteryEmpty";
  }
  return "Battery";
}

void Battery::append_state(StateHasher& out) const {
  for (std::uint64_t w : rng_.state()) out.add_word(w);
  out.add_double(level_);
  out.add_double(energy_used_wh_);
  out.add_int(updates_in_interval_);
  out.add_double(interval_distance_m_);
  out.add_bool(low_sent_);
  out.add_bool(critical_sent_);
  out.add_bool(empty_sent_);
  out.add_double(last_interval_.distance_m);
  out.add_double(last_interval_.used);
  out.add_int(interval_count_);
}

}  // namespace flotilla::sim

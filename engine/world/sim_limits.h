// The documented limits of every time, rate and count a scenario or mission file (or a run
// override) may give (docs/world-format.md, "Limits"): they keep tick counts far inside int64 and
// per-tick divisors inside int, so no input can overflow a conversion or silently run 0 steps.
#pragma once

#include <string>

#include "engine/core/yaml_reader.h"

namespace flotilla::world {

// The longest simulated run: 10^7 s (about 115 days).
inline constexpr double kMaxDuration_s = 1e7;
// The physics step: 10 us to 1 s. With the longest run that is at most 10^12 ticks.
inline constexpr double kMinDt_s = 1e-5;
inline constexpr double kMaxDt_s = 1.0;
// Controller and recorder rates: one sample per 1000 s up to 100 kHz (so 1 / (rate * dt) fits int).
inline constexpr double kMinRate_hz = 1e-3;
inline constexpr double kMaxRate_hz = 1e5;
// Counts of things a mission makes (alarms, random locations, boats) and operator clicks.
inline constexpr long long kMaxCount = 10000;

// A time of the run (a command, a join, an alarm): 0 to kMaxDuration_s.
inline Bounds time_bounds() {
  return Bounds::non_negative(kMaxDuration_s)
      .hint_above("runs are at most 1e+07 s (about 115 days) long");
}
// A duration or period that must be > 0: up to kMaxDuration_s.
inline Bounds period_bounds() {
  return Bounds::positive(kMaxDuration_s)
      .hint_above("runs are at most 1e+07 s (about 115 days) long");
}
inline Bounds dt_bounds() {
  return Bounds::at_least(kMinDt_s, kMaxDt_s)
      .hint_below("the physics step is at least 1e-05 s (100 kHz)")
      .hint_above("the physics step is at most 1 s; planar fidelity uses 1/40 s");
}
inline Bounds rate_bounds() {
  return Bounds::at_least(kMinRate_hz, kMaxRate_hz)
      .hint_below("rates are at least 0.001 Hz (one sample per 1000 s)")
      .hint_above("rates are at most 100 kHz");
}
inline Bounds count_bounds(long long min) {
  return Bounds::in(min, kMaxCount);
}

// The message for a --duration override outside (0, kMaxDuration_s], or "" when it is fine.
inline std::string duration_override_problem(double duration_s) {
  if (!(duration_s > 0.0)) return "--duration must be positive, got " + format_number(duration_s);
  if (!(duration_s <= kMaxDuration_s)) {
    return "--duration must be at most 1e+07 s (about 115 days), got " + format_number(duration_s);
  }
  return "";
}

}  // namespace flotilla::world

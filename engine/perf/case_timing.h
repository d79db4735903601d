// One timed benchmark case of `flotilla bench`: the full model and the bare baseline stepped in
// alternating rounds after a warm-up, best and median rounds by wall and CPU time; and the results
// as CSV rows.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/perf/sim_cases.h"

namespace flotilla::perf {

struct CaseSettings {
  double seconds = 60.0;  // simulated seconds per case (all rounds), within the two bounds below
  long min_boat_steps = 200000;
  long max_boat_steps = 4000000;
  int rounds = 5;
  bool shore = true;
  bool cpu_clock = false;  // report CPU time instead of wall time
};

struct Timing {
  double wall_s = 0.0;  // best round
  double median_wall_s = 0.0;
  double cpu_s = 0.0;  // best round by CPU time
  double median_cpu_s = 0.0;
};

struct CaseResult {
  world::Fidelity fidelity = world::Fidelity::kFull;
  double dt_s = 0.0;
  int boats = 0;
  long steps = 0;  // timed steps per round
  int rounds = 0;
  Timing full, bare;
  double full_speed_mps = 0.0;  // mean boat speed at the end (the full model's boats do move)
  bool cpu_clock = false;
  double secs(const Timing& t) const { return cpu_clock ? t.cpu_s : t.wall_s; }
  double rtf(const Timing& t) const { return steps * dt_s / secs(t); }
  double us_per_boat_step(const Timing& t) const { return secs(t) * 1e6 / (steps * boats); }
  double ratio() const { return secs(full) / secs(bare); }
  double cpu_share() const { return full.cpu_s / full.wall_s; }
};

// Steps per round: the requested simulated seconds (all rounds together), raised to at least
// min_boat_steps boat-steps (few boats: enough work to time) and capped at max_boat_steps (1000
// full-fidelity boats stay affordable); at least 10 steps per round.
long steps_per_round(const CaseSettings& s, double dt_s, int boats);

// Throws physics::PhysicsError.
CaseResult run_case(const CaseSettings& s, const std::shared_ptr<const model::BoatModel>& model,
                    world::Fidelity f, double dt_s, int boats);

// One CSV header and one row per result; false when `path` cannot be written.
bool write_results_csv(const std::string& path, const std::vector<CaseResult>& results);

}  // namespace flotilla::perf

// The summary of a run: simulated and wall time, real-time factor, steps, and per-boat distance,
// battery, energy, collisions and path-following figures (distance and turning against the
// planned paths), as JSON (--summary) and as a short human-readable table.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/sim/path_tracking.h"
#include "engine/sim/simulation.h"

namespace flotilla::sim {

struct RunSummary {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string fidelity;
  double dt_s = 0.0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
  std::int64_t steps = 0;
  std::string end_reason;
  struct Boat {
    std::string name;
    double distance_m = 0.0;
    double battery_end = 0.0;           // level (units or Wh)
    double battery_end_fraction = 0.0;  // of capacity
    double energy_wh = 0.0;
    int collisions = 0;
    int waypoints_reached = 0;
    std::string mode_end;
    PathTrackingTotals tracking;  // distance and turning while following paths
    bool capsized = false;
    bool grounded = false;  // ran onto a shore faster than the model's aground speed
  };
  std::vector<Boat> boats;
  std::map<std::string, int> event_counts;  // by event kind
};

// Counts events as they happen; add it as an observer.
class EventCounter : public StepObserver {
 public:
  void on_step(const Simulation& sim, const std::vector<SimEvent>& events) override;
  const std::map<std::string, int>& counts() const { return counts_; }

 private:
  std::map<std::string, int> counts_;
};

RunSummary summarize(const Simulation& sim, double wall_time_s, const std::string& end_reason,
                     const std::map<std::string, int>& event_counts);
// The summary as JSON (keys sorted, as --summary has always written them); a mission run's
// session adds a "mission" object (mission::mission_summary_to_json).
nlohmann::json summary_to_json(const RunSummary& s);
std::string summary_text(const RunSummary& s);  // a few lines for the terminal

}  // namespace flotilla::sim

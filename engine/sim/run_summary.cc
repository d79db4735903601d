// Run summary construction and formatting.
#include "engine/sim/run_summary.h"

#include <cstdio>

namespace flotilla::sim {

void EventCounter::on_step(const Simulation& /*sim*/, const std::vector<SimEvent>& events) {
  for (const SimEvent& e : events) counts_[to_string(e.kind)]++;
}

RunSummary summarize(const Simulation& sim, double wall_time_s, const std::string& end_reason,
                     const std::map<std::string, int>& event_counts) {
  RunSummary s;
  s.scenario = sim.scenario().name;
  s.seed = sim.scenario().sim.seed;
  s.fidelity = sim.scenario().sim.fidelity == world::Fidelity::kFull ? "full" : "planar";
  s.dt_s = sim.dt_s();
  s.sim_time_s = sim.time_s();
  s.wall_time_s = wall_time_s;
  s.real_time_factor = wall_time_s > 0.0 ? s.sim_time_s / wall_time_s : 0.0;
  s.steps = sim.tick();
  s.end_reason = end_reason;
  for (int i = 0; i < sim.boat_count(); ++i) {
    const Battery& b = sim.battery(i);
    const BoatStats& st = sim.stats(i);
    s.boats.push_back({sim.boat_name(i), st.distance_m, b.level(), b.fraction(), b.energy_used_wh(),
                       st.collisions, st.waypoints_reached, to_string(sim.controller(i).mode()),
                       sim.controller(i).tracking(), st.capsized, st.grounded});
  }
  s.event_counts = event_counts;
  return s;
}

nlohmann::json summary_to_json(const RunSummary& s) {
  nlohmann::json boats = nlohmann::json::array();
  for (const auto& b : s.boats) {
    boats.push_back({{"name", b.name},
                     {"distance_m", b.distance_m},
                     {"battery_end", b.battery_end},
                     {"battery_end_fraction", b.battery_end_fraction},
                     {"energy_wh", b.energy_wh},
                     {"collisions", b.collisions},
                     {"waypoints_reached", b.waypoints_reached},
                     {"mode_end", b.mode_end},
                     {"path_planned_m", b.tracking.planned_m},
                     {"path_travelled_m", b.tracking.travelled_m},
                     {"path_distance_ratio", distance_ratio(b.tracking)},
                     {"turning_rad", b.tracking.turning_rad},
                     {"turning_required_rad", b.tracking.turning_required_rad},
                     {"turning_ratio", turning_ratio(b.tracking)},
                     {"capsized", b.capsized},
                     {"grounded", b.grounded}});
  }
  nlohmann::json j = {{"scenario", s.scenario},
                      {"seed", s.seed},
                      {"fidelity", s.fidelity},
                      {"dt_s", s.dt_s},
                      {"sim_time_s", s.sim_time_s},
                      {"wall_time_s", s.wall_time_s},
                      {"real_time_factor", s.real_time_factor},
                      {"steps", s.steps},
                      {"end_reason", s.end_reason},
                      {"boats", boats},
                      {"events", s.event_counts}};
  return j;
}

std::string summary_text(const RunSummary& s) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "scenario %s (seed %llu, %s fidelity, dt %.4g s): %.1f s simulated in %.2f s wall "
                "(%.0fx real time, %lld steps, ended: %s)\n",
                s.scenario.c_str(), static_cast<unsigned long long>(s.seed), s.fidelity.c_str(),
                s.dt_s, s.sim_time_s, s.wall_time_s, s.real_time_factor,
                static_cast<long long>(s.steps), s.end_reason.c_str());
  out += buf;
  std::snprintf(buf, sizeof buf, "  %-12s %10s %9s %10s %10s %9s %8s %8s  %s\n", "boat",
                "distance_m", "battery", "energy_wh", "waypoints", "contacts", "path_x", "turn_x",
                "mode");
  out += buf;
  for (const auto& b : s.boats) {
    const char* out_of_run = b.capsized ? ", capsized" : b.grounded ? ", grounded" : "";
    std::snprintf(buf, sizeof buf, "  %-12s %10.1f %8.1f%% %10.2f %10d %9d %8.2f %8.2f  %s%s\n",
                  b.name.c_str(), b.distance_m, 100.0 * b.battery_end_fraction, b.energy_wh,
                  b.waypoints_reached, b.collisions, distance_ratio(b.tracking),
                  turning_ratio(b.tracking), b.mode_end.c_str(), out_of_run);
    out += buf;
  }
  if (!s.event_counts.empty()) {
    out += "  events:";
    for (const auto& [k, n] : s.event_counts) out += " " + k + "=" + std::to_string(n);
    out += "\n";
  }
  return out;
}

}  // namespace flotilla::sim

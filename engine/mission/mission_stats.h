// The figures of one mission run (MissionRun::stats()), turned into the run summary by
// mission_summary.h.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flotilla::mission {

// Per-boat mission figures.
struct BoatMissionStats {
  std::string name;
  int locations_visited = 0;
  double idle_s = 0.0;  // not travelling (stopped, drifting, holding) before the plan finished
  int recharges = 0;
  bool stranded = false;  // its battery emptied away from a station
  std::string lost;       // "capsized" or "grounded": out of the mission ("" when not)
};

// The help queue's figures (mission.help_queue; by type in Table 6.1's order: battery_recharge,
// dangerous_area, losing_connection).
struct HelpQueueStats {
  int requests = 0, joins = 0, balks = 0, failures = 0, served = 0;
  double total_wait_s = 0.0;     // sum over served requests of service start - request
  double total_sojourn_s = 0.0;  // sum of service end - request (the thesis' waiting time)
  int max_queue = 0;             // the most requests in the operator's system at once
  std::array<int, 3> requests_by_type{}, balks_by_type{}, failures_by_type{};
};

struct MissionStats {
  std::string plan;
  std::string execution;
  bool plan_completed = false;
  std::optional<double> completion_time_s;  // when it completed (none when it did not)
  int locations = 0;
  int locations_visited = 0;  // distinct locations visited
  int operator_clicks = 0;
  std::map<std::string, int> clicks_by_action;
  int recharges = 0;       // battery swaps completed (the thesis' #rec)
  int pullouts_begun = 0;  // boats the operator pulled out to recharge
  int alarms = 0;
  int plan_starts = 0;                      // missions of the root plan started (1 with interrupts)
  int danger_incidents = 0;                 // the operator stepped in because of the dangerous area
  int max_inside = 0;                       // most boats inside the dangerous area at once
  std::vector<int> inside_at_intervention;  // boats inside at each of those incidents
  std::vector<std::string> stranded_boats;  // boats whose battery emptied away from a station
  std::vector<std::string> lost_boats;      // boats that capsized or ran aground, in that order
  std::vector<BoatMissionStats> boats;
  std::optional<HelpQueueStats> help_queue;                        // with mission.help_queue only
  std::vector<std::pair<std::string, std::string>> final_marking;  // "plan/place" -> tokens
};

}  // namespace flotilla::mission

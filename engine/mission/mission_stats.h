// The figures of one mission run (MissionRun::stats()), turned into the run summary by
// mission_summary.h.
#pragma once

#include <map>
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
};

struct MissionStats {
  std::string plan;
  std::string execution;
  bool plan_completed = false;
  double completion_time_s = 0.0;  // when it completed (0 when it did not)
  int locations = 0;
  int locations_visited = 0;  // distinct locations visited
  int operator_clicks = 0;
  std::map<std::string, int> clicks_by_action;
  int recharges = 0;
  int alarms = 0;
  int plan_starts = 0;  // missions of the root plan started (1 with interrupts)
  std::vector<BoatMissionStats> boats;
  std::vector<std::pair<std::string, std::string>> final_marking;  // "plan/place" -> tokens
};

}  // namespace flotilla::mission

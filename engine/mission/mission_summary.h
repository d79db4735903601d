// The mission part of a run summary (docs/mission-format.md "Summary"): plan completion, operator
// clicks by action, recharges, alarms, per boat visits and idle time, the plan's final marking.
#pragma once

#include <string>

#include "engine/mission/mission_run.h"

namespace flotilla::mission {

// `run_json` (sim::summary_json) with a "mission" object added.
std::string add_mission_summary(const std::string& run_json, const MissionStats& stats);
// A few lines for the terminal, after sim::summary_text.
std::string mission_summary_text(const MissionStats& stats);

}  // namespace flotilla::mission

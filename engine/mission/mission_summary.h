// The mission part of a run summary (docs/mission-format.md "Summary"): plan completion, operator
// clicks by action, recharges, alarms, per boat visits and idle time, the plan's final marking.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "engine/mission/mission_run.h"

namespace flotilla::mission {

// The "mission" object of the run summary (keys in the order of docs/mission-format.md).
nlohmann::ordered_json mission_summary_to_json(const MissionStats& stats);
// A few lines for the terminal, after sim::summary_text.
std::string mission_summary_text(const MissionStats& stats);

}  // namespace flotilla::mission

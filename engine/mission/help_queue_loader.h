// Reads `mission.help_queue` (docs/balking.md, "Help queue in missions") with located
// diagnostics: the discipline, each type's service-time distribution and failure probability,
// and the balking policy (a learned policy's Q-table file is loaded and checked here).
#pragma once

#include <optional>

#include "engine/core/diagnostics.h"
#include "engine/mission/help_queue_spec.h"
#include "engine/world/layered_yaml.h"
#include "engine/world/world_spec.h"

namespace flotilla::mission {

// nullopt when `v` is undefined or after errors (reported to `sink`). `boats` is the mission's
// team size (a learned table must have been trained for at least as many boats).
std::optional<HelpQueueSpec> read_help_queue(const world::LayeredValue& v, int boats,
                                             DiagnosticSink& sink);

}  // namespace flotilla::mission

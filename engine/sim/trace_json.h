// JSON conversions of the trace records (internal to engine/sim: writer and reader share them).
#pragma once

#include <nlohmann/json.hpp>

#include "engine/sim/trace_format.h"

namespace flotilla::sim {

nlohmann::json world_to_json(const world::WorldSpec& w);
world::WorldSpec world_from_json(const nlohmann::json& j);  // throws nlohmann::json::exception
nlohmann::json header_to_json(const TraceHeader& h);
TraceHeader header_from_json(const nlohmann::json& j);
nlohmann::json boat_state_to_json(const TraceBoatState& s);
TraceBoatState boat_state_from_json(const nlohmann::json& j);
nlohmann::json mission_event_to_json(const TraceMissionEvent& e);
TraceMissionEvent mission_event_from_json(const nlohmann::json& j);

}  // namespace flotilla::sim

// JSON conversions of the trace records (internal to engine/sim: writer and reader share them;
// the one codec of each record type).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/sim/trace_format.h"

namespace flotilla::sim {

nlohmann::json world_to_json(const world::WorldSpec& w);
world::WorldSpec world_from_json(const nlohmann::json& j);  // throws nlohmann::json::exception
nlohmann::json header_to_json(const TraceHeader& h);
TraceHeader header_from_json(const nlohmann::json& j);
nlohmann::json boat_state_to_json(const TraceBoatState& s);
TraceBoatState boat_state_from_json(const nlohmann::json& j);
// An event line; `boat_name` is the event's boat ("" for none).
nlohmann::json sim_event_to_json(const SimEvent& e, const std::string& boat_name);
// An event line back, its boat looked up in `boats`; nullopt for a kind this build does not know.
// Throws nlohmann::json::exception for a malformed event.
std::optional<SimEvent> sim_event_from_json(const nlohmann::json& j,
                                            const std::vector<TraceBoat>& boats);
// A mission line (mission_record.cc); nullopt for a kind this build does not know.
nlohmann::json mission_record_to_json(const MissionRecord& r);
std::optional<MissionRecord> mission_record_from_json(const nlohmann::json& j);

}  // namespace flotilla::sim

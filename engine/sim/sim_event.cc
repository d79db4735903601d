// Names of the simulation events and the payload each kind carries.
#include "engine/sim/sim_event.h"

#include <array>
#include <stdexcept>

namespace flotilla::sim {
namespace {

constexpr std::array<SimEventKind, 15> kAllKinds = {
    SimEventKind::kCommand,          SimEventKind::kWaypointReached, SimEventKind::kPathCompleted,
    SimEventKind::kGotoReached,      SimEventKind::kStationEngaged,  SimEventKind::kStationReleased,
    SimEventKind::kBatteryLow,       SimEventKind::kBatteryCritical, SimEventKind::kBatteryEmpty,
    SimEventKind::kBatteryRecharged, SimEventKind::kCollisionBoat,   SimEventKind::kCollisionShore,
    SimEventKind::kCapsized,         SimEventKind::kGrounded,        SimEventKind::kShoreBackOff};

template <class T>
std::size_t index_of() {
  return SimEventPayload(std::in_place_type<T>).index();
}

}  // namespace

const char* to_string(SimEventKind k) {
  switch (k) {
    case SimEventKind::kCommand:
      return "Command";
    case SimEventKind::kWaypointReached:
      return "WaypointReached";
    case SimEventKind::kPathCompleted:
      return "PathCompleted";
    case SimEventKind::kGotoReached:
      return "GotoReached";
    case SimEventKind::kStationEngaged:
      return "StationKeepEngaged";
    case SimEventKind::kStationReleased:
      return "StationKeepReleased";
    case SimEventKind::kBatteryLow:
      return "BatteryLow";
    case SimEventKind::kBatteryCritical:
      return "BatteryCritical";
    case SimEventKind::kBatteryEmpty:
      return "BatteryEmpty";
    case SimEventKind::kBatteryRecharged:
      return "BatteryRecharged";
    case SimEventKind::kCollisionBoat:
      return "CollisionBoat";
    case SimEventKind::kCollisionShore:
      return "CollisionShore";
    case SimEventKind::kCapsized:
      return "Capsized";
    case SimEventKind::kGrounded:
      return "Grounded";
    case SimEventKind::kShoreBackOff:
      return "ShoreBackOff";
  }
  return "Event";
}

std::optional<SimEventKind> sim_event_kind_from_string(const std::string& name) {
  for (SimEventKind k : kAllKinds) {
    if (name == to_string(k)) return k;
  }
  return std::nullopt;
}

const char* to_string(CommandKind k) {
  switch (k) {
    case CommandKind::kPath:
      return "path";
    case CommandKind::kGoto:
      return "goto";
    case CommandKind::kStationKeep:
      return "station_keep";
    case CommandKind::kStop:
      return "stop";
  }
  return "?";
}

std::optional<CommandKind> command_kind_from_string(const std::string& name) {
  for (CommandKind k :
       {CommandKind::kPath, CommandKind::kGoto, CommandKind::kStationKeep, CommandKind::kStop}) {
    if (name == to_string(k)) return k;
  }
  return std::nullopt;
}

std::size_t payload_index_for(SimEventKind k) {
  switch (k) {
    case SimEventKind::kCommand:
      return index_of<CommandStarted>();
    case SimEventKind::kWaypointReached:
      return index_of<WaypointReached>();
    case SimEventKind::kPathCompleted:
    case SimEventKind::kGotoReached:
      return index_of<PathEnded>();
    case SimEventKind::kStationEngaged:
    case SimEventKind::kStationReleased:
      return index_of<std::monostate>();
    case SimEventKind::kBatteryLow:
    case SimEventKind::kBatteryCritical:
    case SimEventKind::kBatteryEmpty:
    case SimEventKind::kBatteryRecharged:
      return index_of<BatteryLevel>();
    case SimEventKind::kCollisionBoat:
    case SimEventKind::kCollisionShore:
      return index_of<Contact>();
    case SimEventKind::kGrounded:
      return index_of<Grounding>();
    case SimEventKind::kCapsized:
    case SimEventKind::kShoreBackOff:
      break;
  }
  return index_of<std::monostate>();
}

SimEvent::SimEvent(Tick tick_, double time_s_, int boat_, SimEventKind kind_,
                   SimEventPayload payload_)
    : tick(tick_), time_s(time_s_), boat(boat_), kind(kind_), payload(std::move(payload_)) {
  if (payload.index() != payload_index_for(kind)) {
    throw std::invalid_argument(std::string("a ") + to_string(kind) +
                                " event cannot carry this payload");
  }
}

}  // namespace flotilla::sim

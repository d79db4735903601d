// Events of a run (battery thresholds, control milestones, contacts, commands), stamped with the
// tick and simulated time at which they happened. Read after each step, recorded in the trace.
// Each kind carries one typed payload (see payload_index_for): a waypoint index is an int, a
// battery level a double, the other boat of a contact a name; no reader reinterprets a number.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

namespace flotilla::sim {

using Tick = std::int64_t;

enum class SimEventKind {
  kCommand,           // CommandStarted
  kWaypointReached,   // WaypointReached
  kPathCompleted,     // PathEnded
  kGotoReached,       // PathEnded
  kStationEngaged,    // no payload
  kStationReleased,   // no payload
  kBatteryLow,        // BatteryLevel
  kBatteryCritical,   // BatteryLevel
  kBatteryEmpty,      // BatteryLevel
  kBatteryRecharged,  // BatteryLevel
  kCollisionBoat,     // Contact: the other boat
  kCollisionShore,    // Contact: the static shape ("shore", "island:<name>", ...)
  kCapsized,          // no payload: rolled or pitched beyond the model's capsize angle
  kGrounded,          // Grounding: ran onto a shore faster than the model's aground speed
  kShoreBackOff,      // no payload: pinned against a shore, the boat backs off (shore_back_off.h)
};

// The trace's kind names ("Command", "WaypointReached", ...; docs/trace-format.md).
const char* to_string(SimEventKind k);
std::optional<SimEventKind> sim_event_kind_from_string(const std::string& name);

enum class CommandKind { kPath, kGoto, kStationKeep, kStop };
const char* to_string(CommandKind k);  // "path", "goto", "station_keep", "stop"
std::optional<CommandKind> command_kind_from_string(const std::string& name);

struct CommandStarted {
  CommandKind command = CommandKind::kStop;
  int waypoints = 0;  // of a path command (0 for the others)
  friend bool operator==(const CommandStarted&, const CommandStarted&) = default;
};
struct WaypointReached {
  int index = 0;  // into the followed waypoint list
  friend bool operator==(const WaypointReached&, const WaypointReached&) = default;
};
struct PathEnded {
  int waypoints = 0;  // of the path or goto that ended (1 for a goto)
  friend bool operator==(const PathEnded&, const PathEnded&) = default;
};
struct BatteryLevel {
  double level = 0.0;  // battery units (distance model) or Wh (energy model)
  friend bool operator==(const BatteryLevel&, const BatteryLevel&) = default;
};
struct Contact {
  std::string other;
  friend bool operator==(const Contact&, const Contact&) = default;
};
struct Grounding {
  std::string shore;       // the static shape ("shore", "island:<name>", ...)
  double speed_mps = 0.0;  // how fast the boat closed on it (ContactBegin::approach_speed_mps)
  friend bool operator==(const Grounding&, const Grounding&) = default;
};

using SimEventPayload = std::variant<std::monostate, CommandStarted, WaypointReached, PathEnded,
                                     BatteryLevel, Contact, Grounding>;

// The index in SimEventPayload of the payload events of kind `k` carry.
std::size_t payload_index_for(SimEventKind k);

struct SimEvent {
  SimEvent() = default;
  // Throws std::invalid_argument when `payload` is not the one `kind` carries.
  SimEvent(Tick tick, double time_s, int boat, SimEventKind kind, SimEventPayload payload = {});

  // The payload as T (std::bad_variant_access when the event carries another one).
  template <class T>
  const T& as() const {
    return std::get<T>(payload);
  }

  Tick tick = 0;
  double time_s = 0.0;
  int boat = -1;  // index of the boat (in the trace: in the header's boat list); -1 for none
  SimEventKind kind = SimEventKind::kStationEngaged;
  SimEventPayload payload;

  friend bool operator==(const SimEvent&, const SimEvent&) = default;
};

}  // namespace flotilla::sim

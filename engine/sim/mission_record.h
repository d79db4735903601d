// The schema of the trace's mission records (docs/trace-format.md, "Mission records"): one typed
// payload per kind, so the mission layer writes, the trace reader reads and the renderer shows the
// same structs; nobody compares kind strings or reinterprets a number. The JSON codec is
// mission_record_to_json / mission_record_from_json (trace_json.h); the file layout is unchanged
// from the untyped records of version 1.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace flotilla::sim {

// --- Enumerations written as names or numbers in the records.

// A plan run's mission: its numbers are the `value` of a plan_status record.
enum class PlanRunStatus { kRunning = 0, kCompleted = 1, kAborted = 2 };
const char* to_string(PlanRunStatus s);  // "running", "completed", "aborted"

enum class IncidentKind { kGeneralAlarm, kBatteryPullout, kDangerousArea };
const char* to_string(IncidentKind k);  // "general_alarm", "battery_pullout", "dangerous_area"
std::optional<IncidentKind> incident_kind_from_string(const std::string& name);

enum class OperatorActionKind {
  kSelectBoats,
  kCreateLocations,
  kTriggerInterrupt,  // argument: the interrupt's name
  kEndInterrupt,      // argument: the interrupt's name
  kAbortPlan,
  kStartPlan,  // argument: the plan's name
};
const char* to_string(OperatorActionKind k);  // "select_boats", ..., "start_plan"
std::optional<OperatorActionKind> operator_action_kind_from_string(const std::string& name);
bool has_argument(OperatorActionKind k);

// A boat's mission state (boat_state records, the renderer's boat labels).
enum class BoatMissionState {
  kIdle,
  kVisiting,
  kAssembling,
  kRecharging,
  kWaiting,
  kTraversing,
  kHolding,
  kDone,
  kCapsized,  // out of the mission for good (the boat's Capsized event)
  kAground,   // out of the mission for good (the boat's Grounded event)
};
const char* to_string(BoatMissionState s);  // "idle", "visiting", ...
std::optional<BoatMissionState> boat_mission_state_from_string(const std::string& name);

// --- Payloads, one per record kind (in MissionRecordKind order).

// `locations`: how many mission locations there are (once, at the start).
struct LocationsAnnounced {
  int count = 0;
  friend bool operator==(const LocationsAnnounced&, const LocationsAnnounced&) = default;
};
// `location_visited`.
struct LocationVisited {
  std::string boat;
  std::string location;  // its name
  int world_index = 0;   // into the header's world.locations
  friend bool operator==(const LocationVisited&, const LocationVisited&) = default;
};
// `operator_action`.
struct OperatorAction {
  OperatorActionKind action = OperatorActionKind::kSelectBoats;
  std::string argument;  // for trigger_interrupt, end_interrupt, start_plan; else ""
  std::string boat;      // the boat concerned, "" for none
  int clicks = 0;
  friend bool operator==(const OperatorAction&, const OperatorAction&) = default;
};
// "trigger_interrupt:recharge", "abort_plan", ... (the record's detail).
std::string action_text(const OperatorAction& a);

struct Incident {
  IncidentKind incident = IncidentKind::kGeneralAlarm;
  std::string boat;  // "" when the incident is about no single boat
  int number = 0;    // the how-manieth of its kind (from 1); begin and end share it
  friend bool operator==(const Incident&, const Incident&) = default;
};
// `incident_begin`, `incident_end`.
struct IncidentBegin : Incident {};
struct IncidentEnd : Incident {};

// `boat_state`: a boat's mission state changed.
struct BoatStateChanged {
  std::string boat;
  BoatMissionState state = BoatMissionState::kIdle;
  friend bool operator==(const BoatStateChanged&, const BoatStateChanged&) = default;
};
// `plan_marking`: every marked place of every live plan instance ("plan/place" -> tokens).
struct PlanMarking {
  std::vector<std::pair<std::string, int>> places;
  friend bool operator==(const PlanMarking&, const PlanMarking&) = default;
};
// `plan_status`: a plan run's mission started or ended.
struct PlanStatusChanged {
  std::string plan;
  PlanRunStatus status = PlanRunStatus::kRunning;
  friend bool operator==(const PlanStatusChanged&, const PlanStatusChanged&) = default;
};
// `spn`: one plan-runtime record (event received, output sent, firing, marking change).
struct SpnRuntimeRecord {
  std::string json;  // as the runtime wrote it (engine/spn/recorder)
  friend bool operator==(const SpnRuntimeRecord&, const SpnRuntimeRecord&) = default;
};

// --- The help queue (mission.help_queue, docs/balking.md): one request of a boat to the
// operator, by its number (from 1), and what became of it. The file writes `detail` = the type,
// `value` = the request number and the kind's own fields below.
struct HelpRequestRef {
  std::string boat;
  std::string type;  // "battery_recharge", "dangerous_area", "losing_connection"
  int request = 0;
  friend bool operator==(const HelpRequestRef&, const HelpRequestRef&) = default;
};
// `help_request`: raised; what the boat saw when it decided (`queue_length`, `tasks_left`).
struct HelpRequested : HelpRequestRef {
  int queue_length = 0;  // requests in the operator's system (waiting + in service), N_q
  int tasks_left = 0;    // locations left on its path
  friend bool operator==(const HelpRequested&, const HelpRequested&) = default;
};
// `help_join`: it joined the queue at `position` (N_q + 1).
struct HelpJoined : HelpRequestRef {
  int position = 0;
  friend bool operator==(const HelpJoined&, const HelpJoined&) = default;
};
// `help_balk`: it did not join.
struct HelpBalked : HelpRequestRef {
  friend bool operator==(const HelpBalked&, const HelpBalked&) = default;
};
// `help_fail`: a balked request failed: `cause` "sampled" (the type's p_fail) or
// "battery_empty" (a battery request's boat ran flat).
struct HelpFailed : HelpRequestRef {
  std::string cause;
  friend bool operator==(const HelpFailed&, const HelpFailed&) = default;
};
// `help_served`: its service ended; `wait_s` in the queue before it, `service_s` its length (the
// sojourn is their sum).
struct HelpServed : HelpRequestRef {
  double wait_s = 0.0;
  double service_s = 0.0;
  friend bool operator==(const HelpServed&, const HelpServed&) = default;
};

using MissionPayload =
    std::variant<LocationsAnnounced, LocationVisited, OperatorAction, IncidentBegin, IncidentEnd,
                 BoatStateChanged, PlanMarking, PlanStatusChanged, SpnRuntimeRecord, HelpRequested,
                 HelpJoined, HelpBalked, HelpFailed, HelpServed>;

// The record kinds, in MissionPayload order (a record's kind is its payload's type).
enum class MissionRecordKind {
  kLocations,
  kLocationVisited,
  kOperatorAction,
  kIncidentBegin,
  kIncidentEnd,
  kBoatState,
  kPlanMarking,
  kPlanStatus,
  kSpn,
  kHelpRequest,
  kHelpJoin,
  kHelpBalk,
  kHelpFail,
  kHelpServed,
};
inline constexpr std::size_t kMissionRecordKinds = 14;
static_assert(std::variant_size_v<MissionPayload> == kMissionRecordKinds);
// The kind names of the file: "locations", "location_visited", ..., "spn", "help_request", ...,
// "help_served".
const char* to_string(MissionRecordKind k);
std::optional<MissionRecordKind> mission_record_kind_from_string(const std::string& name);

// One mission record: when (stamped by Simulation::record_mission_event) and what.
struct MissionRecord {
  std::int64_t tick = 0;
  double time_s = 0.0;
  MissionPayload payload;

  MissionRecordKind kind() const { return static_cast<MissionRecordKind>(payload.index()); }
  // The payload when it is a T, else null.
  template <class T>
  const T* get_if() const {
    return std::get_if<T>(&payload);
  }

  friend bool operator==(const MissionRecord&, const MissionRecord&) = default;
};

}  // namespace flotilla::sim

// Names of the mission-record enumerations and the records' JSON codec (the layout of version 1:
// kind, optional boat, detail, value and places).
#include "engine/sim/mission_record.h"

#include <array>
#include <cmath>
#include <limits>

#include "engine/sim/trace_json.h"

namespace flotilla::sim {

using nlohmann::json;

namespace {

template <class E, std::size_t N>
std::optional<E> from_name(const std::array<E, N>& all, const std::string& name) {
  for (E e : all) {
    if (name == to_string(e)) return e;
  }
  return std::nullopt;
}

constexpr std::array<IncidentKind, 3> kIncidents = {
    IncidentKind::kGeneralAlarm, IncidentKind::kBatteryPullout, IncidentKind::kDangerousArea};
constexpr std::array<OperatorActionKind, 6> kActions = {
    OperatorActionKind::kSelectBoats,      OperatorActionKind::kCreateLocations,
    OperatorActionKind::kTriggerInterrupt, OperatorActionKind::kEndInterrupt,
    OperatorActionKind::kAbortPlan,        OperatorActionKind::kStartPlan};
constexpr std::array<BoatMissionState, 10> kStates = {
    BoatMissionState::kIdle,       BoatMissionState::kVisiting, BoatMissionState::kAssembling,
    BoatMissionState::kRecharging, BoatMissionState::kWaiting,  BoatMissionState::kTraversing,
    BoatMissionState::kHolding,    BoatMissionState::kDone,     BoatMissionState::kCapsized,
    BoatMissionState::kAground};
constexpr std::array<MissionRecordKind, kMissionRecordKinds> kKinds = {
    MissionRecordKind::kLocations,
    MissionRecordKind::kLocationVisited,
    MissionRecordKind::kOperatorAction,
    MissionRecordKind::kIncidentBegin,
    MissionRecordKind::kIncidentEnd,
    MissionRecordKind::kBoatState,
    MissionRecordKind::kPlanMarking,
    MissionRecordKind::kPlanStatus,
    MissionRecordKind::kSpn,
    MissionRecordKind::kHelpRequest,
    MissionRecordKind::kHelpJoin,
    MissionRecordKind::kHelpBalk,
    MissionRecordKind::kHelpFail,
    MissionRecordKind::kHelpServed};

// A record's fields as the file has them.
struct Flat {
  std::string boat, detail;
  double value = 0.0;
  std::vector<std::pair<std::string, int>> places;
};

Flat flatten(const MissionPayload& payload) {
  return std::visit(
      [](const auto& p) -> Flat {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, LocationsAnnounced>) {
          return {{}, {}, static_cast<double>(p.count), {}};
        } else if constexpr (std::is_same_v<T, LocationVisited>) {
          return {p.boat, p.location, static_cast<double>(p.world_index), {}};
        } else if constexpr (std::is_same_v<T, OperatorAction>) {
          return {p.boat, action_text(p), static_cast<double>(p.clicks), {}};
        } else if constexpr (std::is_same_v<T, IncidentBegin> || std::is_same_v<T, IncidentEnd>) {
          return {p.boat, to_string(p.incident), static_cast<double>(p.number), {}};
        } else if constexpr (std::is_same_v<T, BoatStateChanged>) {
          return {p.boat, to_string(p.state), 0.0, {}};
        } else if constexpr (std::is_same_v<T, PlanMarking>) {
          return {{}, {}, 0.0, p.places};
        } else if constexpr (std::is_same_v<T, PlanStatusChanged>) {
          return {{}, p.plan, static_cast<double>(static_cast<int>(p.status)), {}};
        } else if constexpr (std::is_base_of_v<HelpRequestRef, T>) {
          return {p.boat, p.type, static_cast<double>(p.request), {}};
        } else {
          static_assert(std::is_same_v<T, SpnRuntimeRecord>);
          return {{}, p.json, 0.0, {}};
        }
      },
      payload);
}

[[noreturn]] void fail(const json& j, const std::string& kind, const std::string& what) {
  throw json::other_error::create(503, "mission record '" + kind + "': " + what, &j);
}

int integer(const json& j, const std::string& kind, double v) {
  if (!(std::floor(v) == v) || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max()) {
    fail(j, kind, "value " + json(v).dump() + " is not an integer");
  }
  return static_cast<int>(v);
}

template <class E, std::size_t N>
E named(const json& j, const std::string& kind, const std::array<E, N>& all,
        const std::string& name, const char* what) {
  const std::optional<E> e = from_name(all, name);
  if (!e) fail(j, kind, std::string("unknown ") + what + " '" + name + "'");
  return *e;
}

OperatorAction parse_action(const json& j, const std::string& kind, const Flat& f) {
  OperatorAction a;
  const std::size_t colon = f.detail.find(':');
  const std::string name = f.detail.substr(0, colon);
  a.action = named(j, kind, kActions, name, "operator action");
  if (has_argument(a.action) != (colon != std::string::npos)) {
    fail(j, kind,
         "operator action '" + name + "' " +
             (has_argument(a.action) ? "needs an argument (" + name + ":<name>)"
                                     : "takes no argument"));
  }
  if (colon != std::string::npos) a.argument = f.detail.substr(colon + 1);
  a.boat = f.boat;
  a.clicks = integer(j, kind, f.value);
  return a;
}

HelpRequestRef help_ref(const json& j, const std::string& kind, const Flat& f) {
  if (f.boat.empty() || f.detail.empty()) fail(j, kind, "needs a boat and a request type");
  return {f.boat, f.detail, integer(j, kind, f.value)};
}

}  // namespace

const char* to_string(PlanRunStatus s) {
  switch (s) {
    case PlanRunStatus::kRunning:
      return "running";
    case PlanRunStatus::kCompleted:
      return "completed";
    case PlanRunStatus::kAborted:
      return "aborted";
  }
  return "?";
}

const char* to_string(IncidentKind k) {
  switch (k) {
    case IncidentKind::kGeneralAlarm:
      return "general_alarm";
    case IncidentKind::kBatteryPullout:
      return "battery_pullout";
    case IncidentKind::kDangerousArea:
      return "dangerous_area";
  }
  return "?";
}

std::optional<IncidentKind> incident_kind_from_string(const std::string& name) {
  return from_name(kIncidents, name);
}

const char* to_string(OperatorActionKind k) {
  switch (k) {
    case OperatorActionKind::kSelectBoats:
      return "select_boats";
    case OperatorActionKind::kCreateLocations:
      return "create_locations";
    case OperatorActionKind::kTriggerInterrupt:
      return "trigger_interrupt";
    case OperatorActionKind::kEndInterrupt:
      return "end_interrupt";
    case OperatorActionKind::kAbortPlan:
      return "abort_plan";
    case OperatorActionKind::kStartPlan:
      return "start_plan";
  }
  return "?";
}

std::optional<OperatorActionKind> operator_action_kind_from_string(const std::string& name) {
  return from_name(kActions, name);
}

bool has_argument(OperatorActionKind k) {
  return k == OperatorActionKind::kTriggerInterrupt || k == OperatorActionKind::kEndInterrupt ||
         k == OperatorActionKind::kStartPlan;
}

std::string action_text(const OperatorAction& a) {
  std::string s = to_string(a.action);
  if (has_argument(a.action)) s += ":" + a.argument;
  return s;
}

const char* to_string(BoatMissionState s) {
  switch (s) {
    case BoatMissionState::kIdle:
      return "idle";
    case BoatMissionState::kVisiting:
      return "visiting";
    case BoatMissionState::kAssembling:
      return "assembling";
    case BoatMissionState::kRecharging:
      return "recharging";
    case BoatMissionState::kWaiting:
      return "waiting";
    case BoatMissionState::kTraversing:
      return "traversing";
    case BoatMissionState::kHolding:
      return "holding";
    case BoatMissionState::kDone:
      return "done";
    case BoatMissionState::kCapsized:
      return "capsized";
    case BoatMissionState::kAground:
      return "aground";
  }
  return "?";
}

std::optional<BoatMissionState> boat_mission_state_from_string(const std::string& name) {
  return from_name(kStates, name);
}

const char* to_string(MissionRecordKind k) {
  switch (k) {
    case MissionRecordKind::kLocations:
      return "locations";
    case MissionRecordKind::kLocationVisited:
      return "location_visited";
    case MissionRecordKind::kOperatorAction:
      return "operator_action";
    case MissionRecordKind::kIncidentBegin:
      return "incident_begin";
    case MissionRecordKind::kIncidentEnd:
      return "incident_end";
    case MissionRecordKind::kBoatState:
      return "boat_state";
    case MissionRecordKind::kPlanMarking:
      return "plan_marking";
    case MissionRecordKind::kPlanStatus:
      return "plan_status";
    case MissionRecordKind::kSpn:
      return "spn";
    case MissionRecordKind::kHelpRequest:
      return "help_request";
    case MissionRecordKind::kHelpJoin:
      return "help_join";
    case MissionRecordKind::kHelpBalk:
      return "help_balk";
    case MissionRecordKind::kHelpFail:
      return "help_fail";
    case MissionRecordKind::kHelpServed:
      return "help_served";
  }
  return "?";
}

std::optional<MissionRecordKind> mission_record_kind_from_string(const std::string& name) {
  return from_name(kKinds, name);
}

json mission_record_to_json(const MissionRecord& r) {
  const Flat f = flatten(r.payload);
  json j = {{"type", "mission"}, {"tick", r.tick}, {"t", r.time_s}, {"kind", to_string(r.kind())}};
  if (!f.boat.empty()) j["boat"] = f.boat;
  if (!f.detail.empty()) j["detail"] = f.detail;
  if (f.value != 0.0) j["value"] = f.value;
  if (!f.places.empty()) {
    json places = json::array();
    for (const auto& [place, tokens] : f.places) places.push_back(json::array({place, tokens}));
    j["places"] = std::move(places);
  }
  std::visit(
      [&j](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, HelpRequested>) {
          j["queue_length"] = p.queue_length;
          j["tasks_left"] = p.tasks_left;
        } else if constexpr (std::is_same_v<T, HelpJoined>) {
          j["position"] = p.position;
        } else if constexpr (std::is_same_v<T, HelpFailed>) {
          j["cause"] = p.cause;
        } else if constexpr (std::is_same_v<T, HelpServed>) {
          j["wait_s"] = p.wait_s;
          j["service_s"] = p.service_s;
        }
      },
      r.payload);
  return j;
}

std::optional<MissionRecord> mission_record_from_json(const json& j) {
  const std::string kind_name = j.at("kind").get<std::string>();
  const std::optional<MissionRecordKind> kind = mission_record_kind_from_string(kind_name);
  if (!kind) return std::nullopt;  // a kind of a later writer: ignored (docs/trace-format.md)
  MissionRecord r;
  r.tick = j.at("tick").get<std::int64_t>();
  r.time_s = j.at("t").get<double>();
  Flat f;
  f.boat = j.value("boat", std::string());
  f.detail = j.value("detail", std::string());
  f.value = j.value("value", 0.0);
  if (j.contains("places")) {
    for (const auto& p : j.at("places")) {
      f.places.emplace_back(p.at(0).get<std::string>(), p.at(1).get<int>());
    }
  }
  const std::string& k = kind_name;
  switch (*kind) {
    case MissionRecordKind::kLocations:
      r.payload = LocationsAnnounced{integer(j, k, f.value)};
      break;
    case MissionRecordKind::kLocationVisited:
      r.payload = LocationVisited{f.boat, f.detail, integer(j, k, f.value)};
      break;
    case MissionRecordKind::kOperatorAction:
      r.payload = parse_action(j, k, f);
      break;
    case MissionRecordKind::kIncidentBegin:
      r.payload = IncidentBegin{
          {named(j, k, kIncidents, f.detail, "incident"), f.boat, integer(j, k, f.value)}};
      break;
    case MissionRecordKind::kIncidentEnd:
      r.payload = IncidentEnd{
          {named(j, k, kIncidents, f.detail, "incident"), f.boat, integer(j, k, f.value)}};
      break;
    case MissionRecordKind::kBoatState:
      r.payload = BoatStateChanged{f.boat, named(j, k, kStates, f.detail, "boat state")};
      break;
    case MissionRecordKind::kPlanMarking:
      r.payload = PlanMarking{std::move(f.places)};
      break;
    case MissionRecordKind::kPlanStatus: {
      const int v = integer(j, k, f.value);
      if (v < 0 || v > 2) fail(j, k, "status " + std::to_string(v) + " is not 0, 1 or 2");
      r.payload = PlanStatusChanged{f.detail, static_cast<PlanRunStatus>(v)};
      break;
    }
    case MissionRecordKind::kSpn:
      r.payload = SpnRuntimeRecord{f.detail};
      break;
    case MissionRecordKind::kHelpRequest:
      r.payload = HelpRequested{help_ref(j, k, f), j.at("queue_length").get<int>(),
                                j.at("tasks_left").get<int>()};
      break;
    case MissionRecordKind::kHelpJoin:
      r.payload = HelpJoined{help_ref(j, k, f), j.at("position").get<int>()};
      break;
    case MissionRecordKind::kHelpBalk:
      r.payload = HelpBalked{help_ref(j, k, f)};
      break;
    case MissionRecordKind::kHelpFail:
      r.payload = HelpFailed{help_ref(j, k, f), j.at("cause").get<std::string>()};
      break;
    case MissionRecordKind::kHelpServed:
      r.payload = HelpServed{help_ref(j, k, f), j.at("wait_s").get<double>(),
                             j.at("service_s").get<double>()};
      break;
  }
  return r;
}

}  // namespace flotilla::sim

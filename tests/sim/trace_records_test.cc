// The typed trace records: each event and mission payload is written in the layout of version 1
// (byte for byte), read back to the same struct, hand-written version-1 lines still read, kinds of
// later writers are skipped, and malformed records are located errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/core/diagnostics.h"
#include "engine/sim/trace_json.h"
#include "engine/sim/trace_reader.h"

namespace flotilla::sim {
namespace {

using nlohmann::json;

MissionRecord at(MissionPayload p) {
  return MissionRecord{12, 0.5, std::move(p)};
}

struct MissionCase {
  MissionRecord record;
  std::string line;
};

TEST(MissionRecords, EveryKindKeepsTheVersion1LayoutAndReadsBack) {
  const std::string when = R"("t":0.5,"tick":12,"type":"mission")";
  const std::vector<MissionCase> cases = {
      {at(LocationsAnnounced{4}), R"({"kind":"locations",)" + when + R"(,"value":4.0})"},
      {at(LocationVisited{"alpha", "L3", 2}),
       R"({"boat":"alpha","detail":"L3","kind":"location_visited",)" + when + R"(,"value":2.0})"},
      {at(LocationVisited{"alpha", "L1", 0}),  // index 0: no value, as before
       R"({"boat":"alpha","detail":"L1","kind":"location_visited",)" + when + "}"},
      {at(OperatorAction{OperatorActionKind::kTriggerInterrupt, "recharge", "bravo", 2}),
       R"({"boat":"bravo","detail":"trigger_interrupt:recharge","kind":"operator_action",)" + when +
           R"(,"value":2.0})"},
      {at(OperatorAction{OperatorActionKind::kAbortPlan, "", "", 1}),
       R"({"detail":"abort_plan","kind":"operator_action",)" + when + R"(,"value":1.0})"},
      {at(IncidentBegin{{IncidentKind::kGeneralAlarm, "", 3}}),
       R"({"detail":"general_alarm","kind":"incident_begin",)" + when + R"(,"value":3.0})"},
      {at(IncidentEnd{{IncidentKind::kBatteryPullout, "bravo", 1}}),
       R"({"boat":"bravo","detail":"battery_pullout","kind":"incident_end",)" + when +
           R"(,"value":1.0})"},
      {at(BoatStateChanged{"alpha", BoatMissionState::kTraversing}),
       R"({"boat":"alpha","detail":"traversing","kind":"boat_state",)" + when + "}"},
      {at(PlanMarking{{{"clv/execute", 3}, {"clv/start", 0}}}),
       R"({"kind":"plan_marking","places":[["clv/execute",3],["clv/start",0]],)" + when + "}"},
      {at(PlanStatusChanged{"clv", PlanRunStatus::kRunning}),
       R"({"detail":"clv","kind":"plan_status",)" + when + "}"},
      {at(PlanStatusChanged{"clv", PlanRunStatus::kAborted}),
       R"({"detail":"clv","kind":"plan_status",)" + when + R"(,"value":2.0})"},
      {at(SpnRuntimeRecord{R"({"fired":"go"})"}),
       R"({"detail":"{\"fired\":\"go\"}","kind":"spn",)" + when + "}"},
  };
  for (const MissionCase& c : cases) {
    EXPECT_EQ(mission_record_to_json(c.record).dump(), c.line);
    const std::optional<MissionRecord> back = mission_record_from_json(json::parse(c.line));
    ASSERT_TRUE(back.has_value()) << c.line;
    EXPECT_EQ(*back, c.record) << c.line;
    EXPECT_EQ(back->kind(), c.record.kind());
  }
}

TEST(MissionRecords, KindNamesAndActionTexts) {
  EXPECT_STREQ(to_string(MissionRecordKind::kLocationVisited), "location_visited");
  EXPECT_EQ(mission_record_kind_from_string("plan_status"), MissionRecordKind::kPlanStatus);
  EXPECT_FALSE(mission_record_kind_from_string("future_kind").has_value());
  EXPECT_EQ(action_text({OperatorActionKind::kStartPlan, "assemble", "", 7}),
            "start_plan:assemble");
  EXPECT_EQ(action_text({OperatorActionKind::kSelectBoats, "", "", 7}), "select_boats");
  EXPECT_STREQ(to_string(PlanRunStatus::kCompleted), "completed");
  EXPECT_EQ(boat_mission_state_from_string("holding"), BoatMissionState::kHolding);
  EXPECT_EQ(incident_kind_from_string("dangerous_area"), IncidentKind::kDangerousArea);
}

std::string header_line() {
  TraceHeader h;
  h.boats = {{"alpha", "m", "m.urdf"}, {"bravo", "m", "m.urdf"}};
  return header_to_json(h).dump() + "\n";
}

TEST(MissionRecords, HandWrittenVersion1LinesReadAndLaterKindsAreSkipped) {
  const Trace t = parse_trace(
      header_line() +
          R"({"type":"mission","tick":0,"t":0.0,"kind":"locations","value":4})"
          "\n"
          R"({"type":"mission","tick":1,"t":0.1,"kind":"location_visited","boat":"alpha","detail":"L1"})"
          "\n"
          R"({"type":"mission","tick":2,"t":0.2,"kind":"future_kind","detail":"ignored"})"
          "\n"
          R"({"type":"mission","tick":3,"t":0.3,"kind":"plan_status","detail":"clv","value":1})"
          "\n"
          R"({"type":"event","tick":4,"t":0.4,"boat":"bravo","kind":"FutureEvent"})"
          "\n",
      "v1.trace");
  ASSERT_EQ(t.mission.size(), 3u);
  EXPECT_EQ(t.mission[0].payload, MissionPayload(LocationsAnnounced{4}));
  EXPECT_EQ(t.mission[1].payload, MissionPayload(LocationVisited{"alpha", "L1", 0}));
  EXPECT_EQ(t.mission[2].payload,
            MissionPayload(PlanStatusChanged{"clv", PlanRunStatus::kCompleted}));
  EXPECT_EQ(t.mission[2].tick, 3);
  EXPECT_TRUE(t.events.empty());
}

struct BadLine {
  std::string line;
  std::string message;
};

TEST(MissionRecords, MalformedRecordsAreLocatedErrors) {
  const std::string p = "bad.trace:2:1: error: malformed record: ";
  const std::vector<BadLine> cases = {
      {R"({"type":"mission","tick":1,"t":0.1,"kind":"location_visited","detail":"L1","value":1.5})",
       p + "[json.exception.other_error.503] mission record 'location_visited': value 1.5 is not "
           "an integer"},
      {R"({"type":"mission","tick":1,"t":0.1,"kind":"incident_begin","detail":"flood","value":1})",
       p + "[json.exception.other_error.503] mission record 'incident_begin': unknown incident "
           "'flood'"},
      {R"({"type":"mission","tick":1,"t":0.1,"kind":"operator_action","detail":"wave","value":1})",
       p + "[json.exception.other_error.503] mission record 'operator_action': unknown operator "
           "action 'wave'"},
      {R"({"type":"mission","tick":1,"t":0.1,"kind":"operator_action","detail":"start_plan"})",
       p + "[json.exception.other_error.503] mission record 'operator_action': operator action "
           "'start_plan' needs an argument (start_plan:<name>)"},
      {R"({"type":"mission","tick":1,"t":0.1,"kind":"operator_action","detail":"abort_plan:x"})",
       p + "[json.exception.other_error.503] mission record 'operator_action': operator action "
           "'abort_plan' takes no argument"},
      {R"({"type":"mission","tick":1,"t":0.1,"kind":"boat_state","boat":"alpha","detail":"dozing"})",
       p + "[json.exception.other_error.503] mission record 'boat_state': unknown boat state "
           "'dozing'"},
      {R"({"type":"mission","tick":1,"t":0.1,"kind":"plan_status","detail":"clv","value":3})",
       p + "[json.exception.other_error.503] mission record 'plan_status': status 3 is not 0, 1 "
           "or 2"},
      {R"({"type":"event","tick":1,"t":0.1,"boat":"charlie","kind":"GotoReached"})",
       p + "[json.exception.other_error.504] event 'GotoReached': unknown boat 'charlie'"},
      {R"({"type":"event","tick":1,"t":0.1,"boat":"alpha","kind":"Command","detail":"fly"})",
       p + "[json.exception.other_error.504] event 'Command': unknown command 'fly'"},
      {R"({"type":"event","tick":1,"t":0.1,"boat":"alpha","kind":"WaypointReached","value":0.5})",
       p + "[json.exception.other_error.504] event 'WaypointReached': value 0.5 is not an "
           "integer"},
  };
  for (const BadLine& c : cases) {
    try {
      parse_trace(header_line() + c.line + "\n", "bad.trace");
      ADD_FAILURE() << "no error for " << c.line;
    } catch (const LoadError& e) {
      EXPECT_EQ(std::string(e.what()), c.message);
    }
  }
}

TEST(SimEvents, EveryPayloadKeepsTheVersion1LayoutAndReadsBack) {
  const std::vector<TraceBoat> boats = {{"alpha", "m", ""}, {"bravo", "m", ""}};
  const std::string when = R"("t":1.25,"tick":50,"type":"event")";
  struct Case {
    SimEvent event;
    std::string line;
  };
  const std::vector<Case> cases = {
      {SimEvent(50, 1.25, 0, SimEventKind::kCommand, CommandStarted{CommandKind::kPath, 3}),
       R"({"boat":"alpha","detail":"path","kind":"Command",)" + when + R"(,"value":3.0})"},
      {SimEvent(50, 1.25, 1, SimEventKind::kCommand, CommandStarted{CommandKind::kStationKeep}),
       R"({"boat":"bravo","detail":"station_keep","kind":"Command",)" + when + "}"},
      {SimEvent(50, 1.25, 0, SimEventKind::kWaypointReached, WaypointReached{0}),
       R"({"boat":"alpha","kind":"WaypointReached",)" + when + "}"},
      {SimEvent(50, 1.25, 0, SimEventKind::kGotoReached, PathEnded{1}),
       R"({"boat":"alpha","kind":"GotoReached",)" + when + R"(,"value":1.0})"},
      {SimEvent(50, 1.25, 1, SimEventKind::kBatteryLow, BatteryLevel{12.5}),
       R"({"boat":"bravo","kind":"BatteryLow",)" + when + R"(,"value":12.5})"},
      {SimEvent(50, 1.25, 1, SimEventKind::kStationEngaged),
       R"({"boat":"bravo","kind":"StationKeepEngaged",)" + when + "}"},
      {SimEvent(50, 1.25, 0, SimEventKind::kCollisionShore, Contact{"island:rock"}),
       R"({"boat":"alpha","detail":"island:rock","kind":"CollisionShore",)" + when + "}"},
      {SimEvent(50, 1.25, 1, SimEventKind::kCapsized),
       R"({"boat":"bravo","kind":"Capsized",)" + when + "}"},
      {SimEvent(50, 1.25, 0, SimEventKind::kGrounded, Grounding{"shore", 2.75}),
       R"({"boat":"alpha","detail":"shore","kind":"Grounded",)" + when + R"(,"value":2.75})"},
  };
  for (const Case& c : cases) {
    const std::string name = boats[static_cast<std::size_t>(c.event.boat)].name;
    EXPECT_EQ(sim_event_to_json(c.event, name).dump(), c.line);
    const std::optional<SimEvent> back = sim_event_from_json(json::parse(c.line), boats);
    ASSERT_TRUE(back.has_value()) << c.line;
    EXPECT_EQ(*back, c.event) << c.line;
  }
  EXPECT_EQ(cases[0].event.as<CommandStarted>().waypoints, 3);
  EXPECT_THROW((void)cases[0].event.as<WaypointReached>(), std::bad_variant_access);
}

TEST(SimEvents, AKindCarriesOnlyItsOwnPayload) {
  try {
    SimEvent(0, 0.0, 0, SimEventKind::kWaypointReached, BatteryLevel{1.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "a WaypointReached event cannot carry this payload");
  }
  EXPECT_NO_THROW(SimEvent(0, 0.0, 0, SimEventKind::kBatteryEmpty, BatteryLevel{0.0}));
  EXPECT_EQ(sim_event_kind_from_string("StationKeepReleased"), SimEventKind::kStationReleased);
  EXPECT_EQ(command_kind_from_string("stop"), CommandKind::kStop);
}

}  // namespace
}  // namespace flotilla::sim

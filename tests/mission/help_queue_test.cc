// The help queue in a physics-backed mission (issue 12): two boats go critical at the same tick
// and ask the operator; their requests are served one at a time, FIFO by request and SJF by the
// drawn service time; the waiting boat holds station; the operator pulls each out once its
// request is served. A boat that balks its battery request runs on and runs flat. Two runs are
// identical record for record.
#include <gtest/gtest.h>

#include <map>

#include "engine/mission/mission_loader.h"
#include "engine/sim/trace_json.h"
#include "tests/mission/mission_test_util.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::mission {
namespace {

using testing::MissionRecorder;

const std::string kRoot = test_support::source_dir();

// Two boats with identical batteries that reach their critical level after 0.2 m (once: after the
// swap they have 700 m to go), each far from its own dock; `help_queue` is the mission's value.
// Each starts facing its first location, so both cover the 0.2 m in the first battery interval
// (a turn on the spot first moves a hull a few centimetres at a time, and where two such turns
// cross 0.2 m depends on the last bits of their positions and on the battery noise).
std::string two_boat_scenario(const std::string& help_queue, double duration_s = 240) {
  const std::string model = kRoot + "/models/airboat/airboat.urdf";
  std::string text =
      "format: flotilla-scenario/1\n"
      "world:\n"
      "  water: [[0, 0], [240, 0], [240, 240], [0, 240]]\n"
      "  recharge_stations: [{name: sw, position: [20, 20]}, {name: ne, position: [220, 220]}]\n"
      "  locations: [[60, 60], [180, 180]]\n"
      "boats: [{name: a, model: ";
  text += model;
  text +=
      ", position: [60, 20], yaw_deg: 90, battery_fraction: 0.3002},\n        {name: b, model: ";
  text += model;
  text += ", position: [180, 220], yaw_deg: -90, battery_fraction: 0.3002}]\n";
  text += "sim: {fidelity: planar, seed: 6, duration_s: ";
  text += std::to_string(duration_s);
  text += "}\nmission:\n  plan: ";
  text += kRoot;
  text += "/plans/clv_interrupts.yaml\n";
  text +=
      "  battery: {capacity: 1000, units_per_m: 1, critical_fraction: 0.3, low_fraction: 0.3}\n";
  text += "  incidents: {battery_pullout: {swap_time_s: 10}}\n";
  text += "  help_queue: ";
  text += help_queue;
  text += "\n";
  return text;
}

struct Served {
  double time_s;
  sim::HelpServed record;
};

struct QueueRun {
  std::vector<sim::MissionRecord> records;
  std::vector<Served> served;                      // in order
  std::map<int, double> requested_at;              // request -> time
  std::map<std::string, double> max_hold_drift_m;  // boat -> farthest from where it asked
  std::map<std::string, double> pulled_out_at;     // boat -> trigger_interrupt:recharge
  HelpQueueStats stats;
};

QueueRun run_queue(const std::string& scenario_text) {
  test_support::TempDir dir("flotilla-help-queue");
  ScenarioRun run(dir.write("s.yaml", scenario_text));
  MissionRecorder rec;
  run.add_observer(&rec);
  sim::Simulation& sim = run.simulation();
  QueueRun out;
  std::map<std::string, Vec2> asked_at;
  std::map<std::string, bool> waiting;
  std::size_t seen = 0;
  while (!run.finished()) {
    run.step();
    for (; seen < rec.records.size(); ++seen) {
      const sim::MissionRecord& r = rec.records[seen];
      const int index = [&] {
        if (const auto* j = r.get_if<sim::HelpJoined>()) return sim.boat_index(j->boat);
        if (const auto* s = r.get_if<sim::HelpServed>()) return sim.boat_index(s->boat);
        return -1;
      }();
      if (const auto* q = r.get_if<sim::HelpRequested>()) out.requested_at[q->request] = r.time_s;
      if (const auto* j = r.get_if<sim::HelpJoined>()) {
        asked_at[j->boat] = sim.kinematics(index).position_m.head<2>();
        waiting[j->boat] = true;
      }
      if (const auto* s = r.get_if<sim::HelpServed>()) {
        out.served.push_back({r.time_s, *s});
        waiting[s->boat] = false;
      }
      if (const auto* a = r.get_if<sim::OperatorAction>()) {
        if (sim::action_text(*a) == "trigger_interrupt:recharge" &&
            !out.pulled_out_at.contains(a->boat)) {
          out.pulled_out_at[a->boat] = r.time_s;
        }
      }
    }
    for (const auto& [boat, is_waiting] : waiting) {
      if (!is_waiting) continue;
      const Vec2 here = sim.kinematics(sim.boat_index(boat)).position_m.head<2>();
      double& drift = out.max_hold_drift_m[boat];
      drift = std::max(drift, (here - asked_at[boat]).norm());
    }
  }
  out.records = rec.records;
  out.stats = run.mission()->help_desk()->stats();
  return out;
}

const char* kUniformService =
    "{discipline: %s, types: {battery_recharge: {service: {distribution: uniform, min_s: 10, "
    "max_s: 60}}}}";

std::string with_discipline(const char* discipline) {
  std::string s = kUniformService;
  s.replace(s.find("%s"), 2, discipline);
  return s;
}

TEST(HelpQueueMission, TwoRequestsAreQueuedAndServedInTheDisciplinesOrder) {
  const QueueRun fifo = run_queue(two_boat_scenario(with_discipline("fifo")));
  const QueueRun sjf = run_queue(two_boat_scenario(with_discipline("sjf")));
  for (const QueueRun* r : {&fifo, &sjf}) {
    ASSERT_EQ(r->stats.requests, 2);
    ASSERT_EQ(r->stats.joins, 2);
    ASSERT_EQ(r->served.size(), 2u);
    // Both asked at the same tick: one was served at once, the other waited for it.
    EXPECT_EQ(r->requested_at.at(1), r->requested_at.at(2));
    EXPECT_EQ(r->stats.max_queue, 2);
    const sim::HelpServed& first = r->served[0].record;
    const sim::HelpServed& second = r->served[1].record;
    EXPECT_DOUBLE_EQ(first.wait_s, 0.0);
    // One server: the second starts when the first ends (within one control period).
    EXPECT_NEAR(second.wait_s, first.service_s, 0.05);
    EXPECT_NEAR(r->served[1].time_s - r->requested_at.at(1), first.service_s + second.service_s,
                0.1);
    // The operator pulls each boat out when (not before) its request is served.
    for (const Served& s : r->served) {
      ASSERT_TRUE(r->pulled_out_at.contains(s.record.boat)) << s.record.boat;
      EXPECT_NEAR(r->pulled_out_at.at(s.record.boat), s.time_s, 1e-9) << s.record.boat;
    }
    // Waiting boats hold station where they asked (hold radius 5 m, plus the stopping distance).
    for (const auto& [boat, drift] : r->max_hold_drift_m) {
      EXPECT_LT(drift, 8.0) << boat << " drifted while waiting";
    }
    EXPECT_EQ(r->stats.served, 2);
  }
  // FIFO serves by request (a asked first: its event comes first in the tick); SJF the shorter
  // drawn service first. The draws are the same in both runs (common random numbers).
  EXPECT_EQ(fifo.served[0].record.request, 1);
  EXPECT_EQ(fifo.served[1].record.request, 2);
  EXPECT_LE(sjf.served[0].record.service_s, sjf.served[1].record.service_s);
  std::map<int, double> fifo_service;
  for (const Served& s : fifo.served) fifo_service[s.record.request] = s.record.service_s;
  for (const Served& s : sjf.served) {
    EXPECT_DOUBLE_EQ(s.record.service_s, fifo_service.at(s.record.request));
  }
  // With seed 6, a's drawn service is the longer one, so the two disciplines differ here.
  ASSERT_GT(fifo_service.at(1), fifo_service.at(2)) << "pick a seed where SJF reorders";
  EXPECT_EQ(sjf.served[0].record.request, 2);
  EXPECT_LT(sjf.stats.total_wait_s, fifo.stats.total_wait_s);
}

TEST(HelpQueueMission, TwoRunsAreIdentical) {
  const std::string text = two_boat_scenario(with_discipline("sjf"));
  const QueueRun a = run_queue(text);
  const QueueRun b = run_queue(text);
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t i = 0; i < a.records.size(); ++i) {
    ASSERT_EQ(sim::mission_record_to_json(a.records[i]).dump(),
              sim::mission_record_to_json(b.records[i]).dump())
        << "record " << i;
  }
}

TEST(HelpQueueMission, HelpRecordsRoundTripThroughTheTraceCodec) {
  const QueueRun r = run_queue(two_boat_scenario(with_discipline("fifo")));
  int help = 0;
  for (const sim::MissionRecord& m : r.records) {
    const auto back = sim::mission_record_from_json(sim::mission_record_to_json(m));
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(*back, m);
    help += m.kind() >= sim::MissionRecordKind::kHelpRequest ? 1 : 0;
  }
  EXPECT_EQ(help, 2 + 2 + 2);  // two requests, two joins, two served
}

TEST(HelpQueueMission, ABalkedBatteryRequestRunsFlat) {
  // One boat whose battery lasts 30 m, critical after 15 m, its location 150 m away; Naor's rule
  // with a reward below one service's cost balks every request.
  const std::string model = kRoot + "/models/airboat/airboat.urdf";
  std::string text =
      "format: flotilla-scenario/1\n"
      "world:\n"
      "  water: [[0, 0], [240, 0], [240, 240], [0, 240]]\n"
      "  recharge_stations: [{name: dock, position: [20, 20]}]\n"
      "  locations: [[200, 200]]\n"
      "boats: [{name: a, model: ";
  text += model;
  text += ", position: [40, 40], yaw_deg: 45}]\n";
  text += "sim: {fidelity: planar, seed: 3, duration_s: 300}\nmission:\n  plan: ";
  text += kRoot;
  text += "/plans/clv_interrupts.yaml\n";
  text +=
      "  battery: {capacity: 30, units_per_m: 1, critical_fraction: 0.5, low_fraction: 0.6}\n"
      "  incidents: {battery_pullout: {swap_time_s: 10}}\n"
      "  help_queue: {policy: {naor: {reward: 0.1, cost_per_s: 1}}}\n";
  test_support::TempDir dir("flotilla-help-balk");
  ScenarioRun run(dir.write("s.yaml", text));
  MissionRecorder rec;
  run.add_observer(&rec);
  EXPECT_EQ(run.run_to_end().kind, sim::EndKind::kStranded);
  const MissionStats stats = run.mission()->stats();
  ASSERT_TRUE(stats.help_queue.has_value());
  EXPECT_EQ(stats.help_queue->requests, 1);
  EXPECT_EQ(stats.help_queue->balks, 1);
  EXPECT_EQ(stats.help_queue->failures, 1);
  EXPECT_EQ(stats.pullouts_begun, 0) << "a balked request is never served";
  const auto fails = rec.of<sim::HelpFailed>();
  ASSERT_EQ(fails.size(), 1u);
  EXPECT_EQ(fails[0].record.cause, "battery_empty");
  EXPECT_EQ(fails[0].record.type, "battery_recharge");
  EXPECT_GT(fails[0].time_s, rec.of<sim::HelpBalked>().at(0).time_s);
  EXPECT_EQ(stats.stranded_boats, std::vector<std::string>{"a"});
}

TEST(HelpQueueMission, WithoutAHelpQueueNothingChanges) {
  const std::string text = two_boat_scenario(with_discipline("fifo"));
  const std::string plain = text.substr(0, text.find("  help_queue:"));
  test_support::TempDir dir("flotilla-help-none");
  ScenarioRun run(dir.write("s.yaml", plain));
  MissionRecorder rec;
  run.add_observer(&rec);
  run.run_to_end();
  EXPECT_EQ(run.mission()->help_desk(), nullptr);
  EXPECT_FALSE(run.mission()->stats().help_queue.has_value());
  for (const sim::MissionRecord& m : rec.records) {
    EXPECT_LT(m.kind(), sim::MissionRecordKind::kHelpRequest);
  }
  // The instant responder: both pulled out at the tick they went critical.
  EXPECT_EQ(run.mission()->stats().pullouts_begun, 2);
}

// One boat that leaves the base station's 30 m radio range on its way to a location 200 m off.
std::string radio_scenario(const std::string& help_queue) {
  const std::string model = kRoot + "/models/airboat/airboat.urdf";
  std::string text =
      "format: flotilla-scenario/1\n"
      "world:\n"
      "  water: [[0, 0], [240, 0], [240, 240], [0, 240]]\n"
      "  base_station: {position: [20, 20], radio_range_m: 30}\n"
      "  locations: [[180, 180]]\n"
      "boats: [{name: a, model: ";
  text += model;
  text += ", position: [30, 30], yaw_deg: 45}]\n";
  text += "sim: {fidelity: planar, seed: 3, duration_s: 400}\nmission:\n  plan: ";
  text += kRoot;
  text += "/plans/clv_interrupts.yaml\n  help_queue: ";
  text += help_queue;
  text += "\n";
  return text;
}

TEST(HelpQueueMission, ALosingConnectionRequestHoldsTheBoatUntilPermitted) {
  test_support::TempDir dir("flotilla-help-radio");
  ScenarioRun run(dir.write(
      "s.yaml", radio_scenario(
                    "{types: {losing_connection: {service: {distribution: fixed, time_s: 20}}}}")));
  MissionRecorder rec;
  run.add_observer(&rec);
  sim::Simulation& sim = run.simulation();
  std::optional<Vec2> asked;
  double drift = 0.0;
  while (!run.finished()) {
    run.step();
    const Vec2 here = sim.kinematics(0).position_m.head<2>();
    if (!rec.of<sim::HelpJoined>().empty() && rec.of<sim::HelpServed>().empty()) {
      if (!asked) asked = here;
      drift = std::max(drift, (here - *asked).norm());
    }
  }
  ASSERT_TRUE(run.mission()->plan_completed());
  const auto served = rec.of<sim::HelpServed>();
  ASSERT_EQ(served.size(), 1u);
  EXPECT_EQ(served[0].record.type, "losing_connection");
  EXPECT_DOUBLE_EQ(served[0].record.service_s, 20.0);
  EXPECT_NEAR(served[0].time_s - rec.of<sim::HelpJoined>().at(0).time_s, 20.0, 0.05);
  EXPECT_LT(drift, 8.0) << "the boat should hold station while it waits for permission";
  // It went on once permitted: its location is visited after the service.
  ASSERT_EQ(rec.of<sim::LocationVisited>().size(), 1u);
  EXPECT_GT(rec.of<sim::LocationVisited>()[0].time_s, served[0].time_s);
  EXPECT_GE(run.mission()->boat(BoatIndex{0}).idle_s, 19.0) << "holding is idle time";
}

TEST(HelpQueueMission, ABalkedLosingConnectionRequestFailsWithItsProbability) {
  test_support::TempDir dir("flotilla-help-radio-balk");
  ScenarioRun run(
      dir.write("s.yaml", radio_scenario("{types: {losing_connection: {p_fail: 1}}, policy: {naor: "
                                         "{reward: 0.1, cost_per_s: 1}}}")));
  MissionRecorder rec;
  run.add_observer(&rec);
  run.run_to_end();
  ASSERT_TRUE(run.mission()->plan_completed()) << "a counted failure: the boat carries on";
  const auto fails = rec.of<sim::HelpFailed>();
  ASSERT_EQ(fails.size(), 1u);
  EXPECT_EQ(fails[0].record.cause, "sampled");
  EXPECT_EQ(fails[0].record.type, "losing_connection");
  EXPECT_TRUE(rec.of<sim::HelpServed>().empty());
  EXPECT_EQ(run.mission()->stats().help_queue->failures_by_type[2], 1);
}

TEST(HelpQueueMission, DangerousAreaRequestsAreServedOneBoatAtATime) {
  // strait_danger: three boats enter the reeds within five seconds; each asks, waits its turn
  // (5 s per request, FIFO), and is sent through by the dangerous_area interrupt when served.
  // Without boat-boat avoidance: with it the boats space themselves out on the way in and the
  // third asks after the first was served (a queue of 2), which is not what this test is about.
  test_support::TempDir dir("flotilla-help-danger");
  std::string text = "format: flotilla-scenario/1\ninclude: ";
  text += testing::data_path("strait_danger.yaml");
  text +=
      "\nname: strait_danger_help\nmission:\n  help_queue: {types: {dangerous_area: {service: "
      "{distribution: fixed, time_s: 5}}}}\nsim: {avoidance: false}\n";
  ScenarioRun run(dir.write("s.yaml", text));
  MissionRecorder rec;
  run.add_observer(&rec);
  run.run_to_end();
  ASSERT_TRUE(run.mission()->plan_completed());
  const auto served = rec.of<sim::HelpServed>();
  ASSERT_EQ(served.size(), 3u);
  const MissionStats stats = run.mission()->stats();  // by value: h must not outlive it
  const HelpQueueStats& h = *stats.help_queue;
  EXPECT_EQ(h.requests_by_type[1], 3);
  EXPECT_EQ(h.max_queue, 3);
  std::vector<double> interrupts;
  for (const auto& a : rec.of<sim::OperatorAction>()) {
    if (sim::action_text(a.record) == "trigger_interrupt:dangerous_area") {
      interrupts.push_back(a.time_s);
    }
  }
  ASSERT_EQ(interrupts.size(), 3u) << "one interrupt per served boat";
  for (std::size_t i = 0; i < served.size(); ++i) {
    EXPECT_EQ(served[i].record.request, static_cast<int>(i) + 1);
    EXPECT_DOUBLE_EQ(served[i].record.service_s, 5.0);
    EXPECT_DOUBLE_EQ(interrupts[i], served[i].time_s);
    if (i > 0) {
      EXPECT_NEAR(served[i].time_s - served[i - 1].time_s, 5.0, 0.05);
    }
  }
  EXPECT_EQ(run.mission()->stats().danger_incidents, 1);
}

TEST(HelpQueueMission, ShippedScenariosLoad) {
  const MissionScenario sjf = load_mission_scenario(kRoot + "/worlds/clv_lake_help_queue.yaml");
  ASSERT_TRUE(sjf.mission->help_queue.has_value());
  EXPECT_EQ(sjf.mission->help_queue->discipline, queueing::Discipline::kSjf);
  EXPECT_EQ(sjf.mission->help_queue->policy.kind, HelpPolicyKind::kDynamicThreshold);
  // The learned one: the table `flotilla learn balking --method oq` wrote, checked on load.
  const MissionScenario learned =
      load_mission_scenario(kRoot + "/worlds/clv_lake_help_queue_learned.yaml");
  ASSERT_TRUE(learned.mission->help_queue.has_value());
  const HelpPolicySpec& p = learned.mission->help_queue->policy;
  EXPECT_EQ(p.kind, HelpPolicyKind::kQTable);
  ASSERT_TRUE(p.q_tables);
  EXPECT_EQ(p.q_tables->tables.size(), 5u);
  EXPECT_EQ(p.q_tables->schema.name, "balking/oq");
}

}  // namespace
}  // namespace flotilla::mission

// A mission boat that capsizes or runs aground is out of the mission for good: its proxy answers
// ProxyPathFailed {reason} for the path it was on (clv_standard's failure arc takes its token to
// `stranded`), it gets no later order, the records and the stats show it, and the run ends
// "boat_lost" instead of waiting for it to its duration.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "tests/mission/mission_test_util.h"

namespace flotilla::mission {
namespace {

using testing::data_path;
using testing::MissionRecorder;

// The first spn record (plan runtime record) that contains `text` ("" when none).
std::string spn_record_with(const MissionRecorder& rec, const std::string& text) {
  for (const auto& r : rec.of<sim::SpnRuntimeRecord>()) {
    if (r.record.json.find(text) != std::string::npos) return r.record.json;
  }
  return "";
}

std::string path_failed_record(const MissionRecorder& rec) {
  return spn_record_with(rec, "\"ProxyPathFailed\"");
}

// Commands given to `boat` after `time_s` (Command events other than the lost boat's own stop).
class CommandWatch : public sim::StepObserver {
 public:
  explicit CommandWatch(int boat) : boat_(boat) {}
  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& events) override {
    for (const sim::SimEvent& e : events) {
      if (e.boat != boat_) continue;
      if (e.kind == sim::SimEventKind::kCapsized || e.kind == sim::SimEventKind::kGrounded) {
        out_at_s = sim.time_s();
      }
      if (e.kind == sim::SimEventKind::kCommand && out_at_s >= 0.0) ++commands_after;
    }
  }
  double out_at_s = -1.0;
  int commands_after = 0;

 private:
  int boat_;
};

TEST(BoatLost, ACapsizedBoatFailsItsPathThePlanHandlesItAndTheRunEnds) {
  ScenarioRun run(data_path("lake_capsize.yaml"));
  MissionRecorder rec;
  CommandWatch watch(2);
  run.add_observer(&rec);
  run.add_observer(&watch);
  const sim::EndReason end = run.run_to_end();
  const sim::Simulation& sim = run.simulation();
  const MissionStats s = run.mission()->stats();

  ASSERT_GT(watch.out_at_s, 0.0) << "charlie capsized";
  EXPECT_TRUE(sim.stats(2).capsized);
  EXPECT_FALSE(sim.stats(0).capsized || sim.stats(1).capsized) << "the default hulls stay upright";
  EXPECT_EQ(end.kind, sim::EndKind::kBoatLost);
  EXPECT_EQ(end.text().rfind("boat_lost: charlie capsized at (", 0), 0u) << end.text();
  EXPECT_LT(sim.time_s(), watch.out_at_s + 1.0) << "the run ends once the plan heard of it";
  EXPECT_EQ(watch.commands_after, 0) << "no order reaches a capsized boat";

  // The proxy's failure reply, and the plan's failure arc: charlie's token in `stranded`.
  const std::string failed = path_failed_record(rec);
  EXPECT_NE(failed.find("capsized"), std::string::npos) << failed;
  EXPECT_NE(spn_record_with(rec, "\"transition\":\"ran_flat\""), "")
      << "clv_standard's failure arc fired";
  const std::string stranded = spn_record_with(rec, "\"place\":\"stranded\"");
  EXPECT_NE(stranded.find("charlie"), std::string::npos)
      << "charlie's token went there: " << stranded;

  // Records and stats.
  const auto states = rec.of<sim::BoatStateChanged>();
  ASSERT_FALSE(states.empty());
  const auto last_charlie = std::find_if(states.rbegin(), states.rend(),
                                         [](const auto& r) { return r.record.boat == "charlie"; });
  ASSERT_NE(last_charlie, states.rend());
  EXPECT_EQ(last_charlie->record.state, sim::BoatMissionState::kCapsized);
  EXPECT_EQ(s.lost_boats, std::vector<std::string>{"charlie"});
  EXPECT_EQ(s.boats.at(2).lost, "capsized");
  EXPECT_EQ(s.boats.at(0).lost, "");
  EXPECT_FALSE(s.plan_completed);
  const std::vector<BoatIndex> joined = run.mission()->joined_boats();
  EXPECT_EQ(std::count(joined.begin(), joined.end(), BoatIndex{2}), 0)
      << "the operator and the allocation no longer count it";
  EXPECT_TRUE(run.mission()->proxy(BoatIndex{2}).lost());
}

TEST(BoatLost, ABoatDrivenAgroundMidPathIsLostAndTheRunEnds) {
  ScenarioRun run(data_path("lake_aground.yaml"));
  MissionRecorder rec;
  CommandWatch watch(2);
  run.add_observer(&rec);
  run.add_observer(&watch);
  sim::Simulation& sim = run.simulation();
  // Until charlie follows its path, then straight at the east shore (x ~ 294 m at y = 120 m) at
  // full thrust, as if its helm failed.
  while (!run.finished() && run.mission()->proxy(BoatIndex{2}).order().kind != OrderKind::kPath) {
    run.step();
  }
  ASSERT_FALSE(run.finished());
  const double sent_at_s = sim.time_s();
  sim.go_to(2, {340.0, sim.kinematics(2).position_m.y()}, 5.0);
  const sim::EndReason end = run.run_to_end();
  const MissionStats s = run.mission()->stats();

  ASSERT_GT(watch.out_at_s, sent_at_s) << "charlie ran aground";
  EXPECT_TRUE(sim.stats(2).grounded);
  EXPECT_EQ(end.kind, sim::EndKind::kBoatLost);
  EXPECT_EQ(end.text().rfind("boat_lost: charlie ran aground at (", 0), 0u) << end.text();
  EXPECT_LT(sim.time_s(), watch.out_at_s + 1.0) << "never a silent hang to the duration";
  EXPECT_EQ(watch.commands_after, 0);
  const std::string failed = path_failed_record(rec);
  EXPECT_NE(failed.find("grounded"), std::string::npos) << failed;
  EXPECT_EQ(s.lost_boats, std::vector<std::string>{"charlie"});
  EXPECT_EQ(s.boats.at(2).lost, "grounded");
  const auto states = rec.of<sim::BoatStateChanged>();
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states.back().record.boat, "charlie");
  EXPECT_EQ(states.back().record.state, sim::BoatMissionState::kAground);
}

}  // namespace
}  // namespace flotilla::mission

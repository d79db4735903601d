// session::RunSession: the summary as one JSON value, every end reason and its exit status, a stop
// request that keeps what was recorded, extra observers and outputs, set-up errors.
#include "engine/session/run_session.h"

#include <gtest/gtest.h>

#include <sstream>

#include "engine/core/file_io.h"
#include "engine/mission/mission_summary.h"
#include "engine/physics/water_world.h"
#include "engine/sim/trace_reader.h"
#include "tests/support/source_paths.h"
#include "tests/support/temp_dir.h"

namespace flotilla::session {
namespace {

const std::string kRoot = test_support::source_dir();

using test_support::TempDir;

// Every message a session reports, in order, as "D: text" (diagnostic) or "E: text" (error).
struct Messages {
  std::vector<std::string> lines;
  JobControl control(const StopFlag* stop = nullptr) {
    JobControl c;
    c.stop = stop;
    c.report = [this](MessageKind kind, const std::string& text) {
      lines.push_back((kind == MessageKind::kDiagnostic ? "D: " : "E: ") + text);
    };
    return c;
  }
};

RunSettings planar_lake(double duration_s) {
  RunSettings s;
  s.scenario = kRoot + "/worlds/lake.yaml";
  s.overrides.fidelity = world::Fidelity::kPlanar;
  s.overrides.duration_s = duration_s;
  return s;
}

// Calls `act` on the step it reaches `tick`, and counts the steps it sees.
class AtTick : public sim::StepObserver {
 public:
  AtTick(sim::Tick tick, std::function<void()> act) : tick_(tick), act_(std::move(act)) {}
  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& events) override {
    ++steps;
    last_tick = sim.tick();
    event_count += static_cast<int>(events.size());
    if (sim.tick() == tick_ && act_) act_();
  }
  int steps = 0;
  sim::Tick last_tick = -1;
  int event_count = 0;

 private:
  sim::Tick tick_;
  std::function<void()> act_;
};

// An output that records how the session drove it; optionally throws at a tick.
class ProbeOutput : public RunOutput {
 public:
  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& /*events*/) override {
    ++steps;
    if (fail_at && sim.tick() == *fail_at) throw OutputError("probe: frame 7 cannot be written");
    if (diverge_at && sim.tick() == *diverge_at) {
      throw physics::PhysicsError("alpha", sim.time_s(), "hull speed 1e9 m/s");
    }
    if (done_at && sim.tick() >= *done_at) done_ = true;
  }
  bool done() const override { return done_; }
  void finish(const sim::Simulation& sim, const sim::EndReason& end, bool completed) override {
    finished_at = sim.tick();
    finish_end = end;
    finish_completed = completed;
  }
  std::string end_note(const sim::EndReason& end) const override {
    return "probe saw the end '" + end.text() + "'";
  }
  std::optional<sim::Tick> fail_at, diverge_at, done_at;
  int steps = 0;
  sim::Tick finished_at = -1;
  sim::EndReason finish_end;
  bool finish_completed = false;

 private:
  bool done_ = false;
};

TEST(RunSession, SummaryIsOneValueWithTheKeysOfTheRunAndTheMission) {
  TempDir dir;
  RunSettings s;
  s.scenario = kRoot + "/worlds/clv_lake.yaml";
  s.overrides.fidelity = world::Fidelity::kPlanar;
  s.overrides.duration_s = 20.0;
  s.summary_path = dir.file("summary.json");
  RunSession session(s);
  const RunResult& r = session.run();
  EXPECT_EQ(r.exit_status, 0);
  const nlohmann::ordered_json& j = r.summary;
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  // The run's keys sorted (as --summary has always written them), then the mission's.
  EXPECT_EQ(keys, (std::vector<std::string>{"boats", "dt_s", "end_reason", "events", "fidelity",
                                            "real_time_factor", "scenario", "seed", "sim_time_s",
                                            "steps", "wall_time_s", "mission"}));
  const sim::Simulation& sim = session.simulation();
  EXPECT_EQ(j.at("scenario"), "clv_lake");
  EXPECT_EQ(j.at("seed").get<std::uint64_t>(), 2024u);
  EXPECT_EQ(j.at("fidelity"), "planar");
  EXPECT_DOUBLE_EQ(j.at("dt_s").get<double>(), 1.0 / 40.0);
  EXPECT_DOUBLE_EQ(j.at("sim_time_s").get<double>(), 20.0);
  EXPECT_EQ(j.at("steps").get<std::int64_t>(), sim.tick());
  EXPECT_EQ(j.at("end_reason"), "duration");
  EXPECT_DOUBLE_EQ(j.at("wall_time_s").get<double>(), r.wall_time_s);
  ASSERT_EQ(j.at("boats").size(), 3u);
  EXPECT_EQ(j.at("boats").at(1).at("name"), "bravo");
  EXPECT_DOUBLE_EQ(j.at("boats").at(1).at("distance_m").get<double>(), sim.stats(1).distance_m);
  EXPECT_GE(j.at("events").at("Command").get<int>(), 3);
  // The mission object is MissionStats as JSON, unchanged.
  const nlohmann::ordered_json expected_mission =
      mission::mission_summary_to_json(session.scenario_run().mission()->stats());
  EXPECT_EQ(j.at("mission"), expected_mission);
  EXPECT_EQ(j.at("mission").at("plan"), "clv_interrupts");
  EXPECT_EQ(j.at("mission").at("locations").get<int>(), 20);
  // The file holds that value, pretty-printed.
  EXPECT_EQ(read_file(s.summary_path).value(), j.dump(2) + "\n");
  EXPECT_NE(r.summary_text.find("scenario clv_lake (seed 2024, planar fidelity"), std::string::npos)
      << r.summary_text;
  EXPECT_NE(r.summary_text.find("  mission clv_interrupts (interrupt): not completed"),
            std::string::npos)
      << r.summary_text;
}

TEST(RunSession, ScenarioWithoutMissionHasNoMissionObject) {
  RunSession session(planar_lake(2.0));
  const RunResult& r = session.run();
  EXPECT_FALSE(r.summary.contains("mission"));
  EXPECT_EQ(r.summary.at("scenario"), "lake");
  EXPECT_EQ(r.summary_text.find("mission"), std::string::npos);
}

TEST(RunSession, DurationEnd) {
  RunSession session(planar_lake(3.0));
  const RunResult& r = session.run();
  EXPECT_EQ(r.end.kind, sim::EndKind::kDuration);
  EXPECT_EQ(r.end.text(), "duration");
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_EQ(session.simulation().tick(), 120);
}

TEST(RunSession, PlanCompletedEnd) {
  RunSettings s;
  s.scenario = kRoot + "/worlds/clv_lake.yaml";
  s.overrides.fidelity = world::Fidelity::kPlanar;
  RunSession session(s);
  const RunResult& r = session.run();
  EXPECT_EQ(r.end.kind, sim::EndKind::kPlanCompleted);
  EXPECT_EQ(r.summary.at("end_reason"), "plan_completed");
  EXPECT_TRUE(r.summary.at("mission").at("plan_completed").get<bool>());
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_LT(session.simulation().tick(), session.simulation().duration_ticks());
}

TEST(RunSession, IdleEnd) {
  TempDir dir;
  const std::string path = dir.write("idle.yaml",
                                     "format: flotilla-scenario/1\n"
                                     "name: idle\n"
                                     "world:\n"
                                     "  name: pond\n"
                                     "  water: [[0, 0], [100, 0], [100, 100], [0, 100]]\n"
                                     "boats:\n"
                                     "  - {name: a, model: " +
                                         kRoot +
                                         "/models/airboat/airboat.urdf, position: [50, 50]}\n"
                                         "sim: {fidelity: planar, duration_s: 100, "
                                         "stop_when_idle: true}\n"
                                         "commands:\n"
                                         "  - {boat: a, goto: [60, 50], radius_m: 2}\n");
  RunSettings s;
  s.scenario = path;
  RunSession session(s);
  const RunResult& r = session.run();
  EXPECT_EQ(r.end.kind, sim::EndKind::kIdle);
  EXPECT_EQ(r.summary.at("end_reason"), "idle");
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_GT(session.simulation().time_s(), 1.0);
  EXPECT_LT(session.simulation().time_s(), 100.0);
}

TEST(RunSession, StopRequestInterruptsAndKeepsWhatWasRecorded) {
  TempDir dir;
  RunSettings s = planar_lake(1000.0);
  s.trace_path = dir.file("run.trace");
  s.csv_path = dir.file("run.csv");
  s.summary_path = dir.file("summary.json");
  RunSession session(s);
  StopFlag stop;
  AtTick at(403, [&] { stop.request(); });  // 10.075 s: off the 10 Hz record grid
  session.add_observer(&at);
  Messages messages;
  const RunResult& r = session.run(messages.control(&stop));
  EXPECT_EQ(r.exit_status, exit_status::kInterrupted);
  EXPECT_EQ(r.end.kind, sim::EndKind::kInterrupted);
  EXPECT_EQ(session.simulation().tick(), 403);
  EXPECT_EQ(messages.lines,
            (std::vector<std::string>{"E: interrupted at t=10.075000 s; outputs kept"}));

  const sim::Trace t = sim::read_trace(s.trace_path);
  ASSERT_TRUE(t.end.has_value());
  EXPECT_EQ(t.end->reason, "interrupted");
  EXPECT_DOUBLE_EQ(t.end->time_s, 10.075);
  ASSERT_FALSE(t.samples.empty());
  EXPECT_DOUBLE_EQ(t.samples.back().time_s, 10.075);  // the final sample, off the grid
  // The CSV has the same last sample for every boat (it was flushed at the end).
  const std::string csv = read_file(s.csv_path).value();
  std::istringstream lines(csv);
  std::string line, last;
  int rows_at_end = 0;
  std::getline(lines, line);  // the header
  while (std::getline(lines, line)) {
    if (std::stod(line.substr(0, line.find(','))) == session.simulation().time_s()) ++rows_at_end;
    last = line;
  }
  EXPECT_EQ(rows_at_end, 3) << last;
  EXPECT_NE(last.find(",charlie,"), std::string::npos) << last;
  const auto j = nlohmann::json::parse(read_file(s.summary_path).value());
  EXPECT_EQ(j.at("end_reason"), "interrupted");
  EXPECT_DOUBLE_EQ(j.at("sim_time_s").get<double>(), 10.075);
}

// Ctrl-C as the command line gets it: SIGINT, turned into the stop request by ScopedSigintStop.
TEST(RunSession, SigintDuringTheRunStopsIt) {
  TempDir dir;
  RunSettings s = planar_lake(1000.0);
  s.trace_path = dir.file("run.trace");
  RunSession session(s);
  StopFlag stop;
  ScopedSigintStop sigint(stop);
  AtTick at(100, [] { std::raise(SIGINT); });
  session.add_observer(&at);
  JobControl control;
  control.stop = &stop;
  const RunResult& r = session.run(control);
  EXPECT_EQ(r.exit_status, exit_status::kInterrupted);
  EXPECT_EQ(session.simulation().tick(), 100);
  const sim::Trace t = sim::read_trace(s.trace_path);
  ASSERT_TRUE(t.end.has_value());
  EXPECT_EQ(t.end->reason, "interrupted");
  EXPECT_DOUBLE_EQ(t.end->time_s, 2.5);
}

TEST(RunSession, StopRequestedBeforeTheFirstStep) {
  RunSession session(planar_lake(10.0));
  StopFlag stop;
  stop.request();
  Messages messages;
  const RunResult& r = session.run(messages.control(&stop));
  EXPECT_EQ(r.exit_status, 130);
  EXPECT_EQ(session.simulation().tick(), 0);
  EXPECT_EQ(r.summary.at("steps").get<int>(), 0);
}

TEST(RunSession, ExtraObserverSeesEveryStep) {
  RunSession session(planar_lake(5.0));
  AtTick watch(-1, {});
  session.add_observer(&watch);
  const RunResult& r = session.run();
  EXPECT_EQ(watch.steps, 200);
  EXPECT_EQ(watch.last_tick, 200);
  int counted = 0;
  for (const auto& [kind, n] : r.summary.at("events").items()) counted += n.get<int>();
  EXPECT_EQ(watch.event_count, counted);
}

TEST(RunSession, ProgressInSimulatedSeconds) {
  RunSession session(planar_lake(30.0));
  std::vector<Progress> seen;
  JobControl c;
  c.progress = [&](const Progress& p) { seen.push_back(p); };
  session.run(c);
  ASSERT_EQ(seen.size(), 1200u / 256u);  // every 256 ticks
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_DOUBLE_EQ(seen[i].done, 256.0 * static_cast<double>(i + 1) / 40.0);
    EXPECT_DOUBLE_EQ(seen[i].total, 30.0);
  }
}

TEST(RunSession, OutputIsFinishedAfterANormalEndAndItsNoteReported) {
  RunSession session(planar_lake(2.0));
  auto probe = std::make_unique<ProbeOutput>();
  ProbeOutput* p = probe.get();
  session.add_output(std::move(probe));
  Messages messages;
  const RunResult& r = session.run(messages.control());
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_EQ(p->steps, 80);
  EXPECT_EQ(p->finished_at, 80);
  EXPECT_TRUE(p->finish_completed);
  EXPECT_EQ(p->finish_end.kind, sim::EndKind::kDuration);
  EXPECT_EQ(messages.lines, (std::vector<std::string>{"E: probe saw the end 'duration'"}));
}

TEST(RunSession, StopsWhenEveryOutputIsDone) {
  RunSettings s = planar_lake(100.0);
  s.stop_when_outputs_done = true;
  s.outputs.push_back([](const sim::Simulation&) {
    auto p = std::make_unique<ProbeOutput>();
    p->done_at = 50;
    return p;
  });
  RunSession session(s);
  const RunResult& r = session.run();
  EXPECT_EQ(session.simulation().tick(), 50);
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_EQ(r.end.kind, sim::EndKind::kIdle);  // before the duration, as ScenarioRun says
}

TEST(RunSession, FailingOutputEndsTheRunWithAnErrorAndStatus2) {
  TempDir dir;
  RunSettings s = planar_lake(100.0);
  s.trace_path = dir.file("run.trace");
  RunSession session(s);
  auto probe = std::make_unique<ProbeOutput>();
  probe->fail_at = 30;
  ProbeOutput* p = probe.get();
  session.add_output(std::move(probe));
  Messages messages;
  const RunResult& r = session.run(messages.control());
  EXPECT_EQ(r.exit_status, exit_status::kBadInput);
  EXPECT_EQ(r.end.kind, sim::EndKind::kError);
  EXPECT_EQ(r.end.text(), "error: probe: frame 7 cannot be written");
  EXPECT_FALSE(p->finish_completed);
  EXPECT_EQ(messages.lines,
            (std::vector<std::string>{"E: probe: frame 7 cannot be written",
                                      "E: probe saw the end 'error: probe: frame 7 cannot be "
                                      "written'"}));
  const sim::Trace t = sim::read_trace(s.trace_path);
  ASSERT_TRUE(t.end.has_value());
  EXPECT_EQ(t.end->reason, "error: probe: frame 7 cannot be written");
  EXPECT_EQ(r.summary.at("end_reason"), "error: probe: frame 7 cannot be written");
}

TEST(RunSession, PhysicsDivergingIsStatus3) {
  RunSession session(planar_lake(100.0));
  auto probe = std::make_unique<ProbeOutput>();
  probe->diverge_at = 12;
  session.add_output(std::move(probe));
  Messages messages;
  const RunResult& r = session.run(messages.control());
  EXPECT_EQ(r.exit_status, exit_status::kPhysicsDiverged);
  EXPECT_EQ(r.end.kind, sim::EndKind::kError);
  ASSERT_FALSE(messages.lines.empty());
  EXPECT_NE(messages.lines.front().find("hull speed 1e9 m/s"), std::string::npos)
      << messages.lines.front();
  EXPECT_EQ(r.end.text(), "error: " + messages.lines.front().substr(3));
}

TEST(RunSession, RunsOnce) {
  RunSession session(planar_lake(1.0));
  session.run();
  EXPECT_THROW(session.run(), std::logic_error);
}

// --- Set-up errors: SetupError from the constructor, exit status 2 from run_session.

TEST(RunSessionSetup, MissingScenario) {
  TempDir dir;
  RunSettings s;
  s.scenario = dir.file("nope.yaml");
  try {
    RunSession session(s);
    FAIL() << "no error";
  } catch (const SetupError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot load scenario '" + s.scenario + "'");
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_NE(e.diagnostics()[0].find(s.scenario + ": error: cannot read scenario file"),
              std::string::npos)
        << e.diagnostics()[0];
  }
  Messages messages;
  const RunResult r = run_session(s, messages.control());
  EXPECT_EQ(r.exit_status, 2);
  ASSERT_EQ(messages.lines.size(), 2u);
  EXPECT_TRUE(messages.lines[0].starts_with("D: " + s.scenario + ": error: cannot read"))
      << messages.lines[0];
  EXPECT_EQ(messages.lines[1], "E: cannot load scenario '" + s.scenario + "'");
}

TEST(RunSessionSetup, NonPositiveDuration) {
  RunSettings s = planar_lake(0.0);
  Messages messages;
  EXPECT_EQ(run_session(s, messages.control()).exit_status, 2);
  EXPECT_EQ(messages.lines, (std::vector<std::string>{"E: --duration must be positive, got 0"}));
}

TEST(RunSessionSetup, DurationAboveTheLimit) {
  RunSettings s = planar_lake(1e300);
  Messages messages;
  EXPECT_EQ(run_session(s, messages.control()).exit_status, 2);
  EXPECT_EQ(messages.lines,
            (std::vector<std::string>{"E: --duration must be at most 1e+07 s (about 115 days), got "
                                      "1e+300"}));
}

TEST(RunSessionSetup, UnwritableOutputs) {
  RunSettings s = planar_lake(1.0);
  s.trace_path = "/nonexistent-dir/x.trace";
  Messages m1;
  EXPECT_EQ(run_session(s, m1.control()).exit_status, 2);
  ASSERT_FALSE(m1.lines.empty());
  EXPECT_NE(m1.lines.back().find("E: cannot write trace file '/nonexistent-dir/x.trace'"),
            std::string::npos)
      << m1.lines.back();
  s.trace_path.clear();
  s.summary_path = "/nonexistent-dir/s.json";
  Messages m2;
  EXPECT_EQ(run_session(s, m2.control()).exit_status, 2);
  EXPECT_EQ(m2.lines,
            (std::vector<std::string>{"E: cannot write summary file '/nonexistent-dir/s.json'"}));
}

TEST(RunSessionSetup, OutputThatCannotStart) {
  RunSettings s = planar_lake(1.0);
  s.outputs.push_back([](const sim::Simulation&) -> std::unique_ptr<RunOutput> {
    throw SetupError("cannot load the boat models to render", {"m.urdf:3:1: error: bad joint"});
  });
  Messages messages;
  EXPECT_EQ(run_session(s, messages.control()).exit_status, 2);
  EXPECT_EQ(messages.lines, (std::vector<std::string>{"D: m.urdf:3:1: error: bad joint",
                                                      "E: cannot load the boat models to render"}));
}

// --- The stop flag and Ctrl-C.

extern "C" void previous_handler(int /*signal*/) {}

TEST(ScopedSigintStop, SigintRequestsTheStopAndThePreviousHandlerComesBack) {
  auto before = std::signal(SIGINT, previous_handler);
  StopFlag stop;
  {
    ScopedSigintStop scope(stop);
    EXPECT_FALSE(stop.requested());
    std::raise(SIGINT);
    EXPECT_TRUE(stop.requested());
  }
  EXPECT_EQ(std::signal(SIGINT, before), &previous_handler);
  stop.clear();
  EXPECT_FALSE(stop.requested());
}

TEST(EndReason, Texts) {
  EXPECT_EQ(sim::EndReason(sim::EndKind::kDuration).text(), "duration");
  EXPECT_EQ(sim::EndReason(sim::EndKind::kIdle).text(), "idle");
  EXPECT_EQ(sim::EndReason(sim::EndKind::kPlanCompleted).text(), "plan_completed");
  EXPECT_EQ(sim::EndReason(sim::EndKind::kInterrupted).text(), "interrupted");
  EXPECT_EQ(sim::EndReason::failed("boat alpha diverged").text(), "error: boat alpha diverged");
}

}  // namespace
}  // namespace flotilla::session

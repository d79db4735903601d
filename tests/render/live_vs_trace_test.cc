// Frames rendered during a run equal the frames rendered afterwards from its recorded trace, for
// the same times (mission records included, written by a control hook as the mission layer does).
#include <gtest/gtest.h>

#include "engine/sim/scenario_setup.h"
#include "engine/sim/simulation.h"
#include "engine/sim/trace_reader.h"
#include "engine/sim/trace_writer.h"
#include "engine/world/scenario_loader.h"
#include "render/live_frames.h"
#include "tests/render/render_fixtures.h"
#include "tests/support/source_paths.h"

namespace flotilla::render {
namespace {

// Keeps every frame it gets.
class CaptureOutput : public FrameOutput {
 public:
  Image take_buffer() override { return Image(); }
  void put(Image frame, std::int64_t index, double time_s) override {
    EXPECT_EQ(index, static_cast<std::int64_t>(frames_.size()));
    frames_.push_back(std::move(frame));
    times_.push_back(time_s);
  }
  void finish() override {}
  std::int64_t frames() const override { return static_cast<std::int64_t>(frames_.size()); }
  std::vector<Image> frames_;
  std::vector<double> times_;
};

// Writes a few mission records, as engine/mission will.
class MissionHook : public sim::ControlHook {
 public:
  void on_control_tick(sim::Simulation& sim) override {
    const double t = sim.time_s();
    if (!began_ && t >= 2.0) {
      began_ = true;
      sim.record_mission(sim::IncidentBegin{{sim::IncidentKind::kGeneralAlarm, "alpha", 1}});
      sim.record_mission(sim::OperatorAction{sim::OperatorActionKind::kAbortPlan, "", "", 2});
      sim.record_mission(sim::LocationVisited{"bravo", "L2", 1});
    }
    if (!marked_ && t >= 3.3) {
      marked_ = true;
      sim.record_mission(sim::PlanMarking{{{"p/a", 2}, {"p/b", 1}}});
    }
  }

 private:
  bool began_ = false, marked_ = false;
};

TEST(LiveFrames, EqualTheFramesOfTheRecordedTrace) {
  testing::TempDir dir;
  world::ScenarioSpec scenario =
      world::load_scenario(test_support::source_dir() + "/worlds/lake.yaml");
  scenario.sim.duration_s = 6.0;
  const auto models = sim::load_boat_models(scenario);
  sim::Simulation simulation(scenario, models);
  MissionHook hook;
  simulation.set_control_hook(&hook);
  sim::TraceWriter writer(dir.file("run.trace"), simulation);
  FrameSchedule schedule;
  schedule.from_s = 0.0;
  schedule.to_s = 6.0;
  schedule.fps = 4;
  schedule.speedup = 1.3;  // frame times fall between samples
  CaptureOutput live_out;
  const RenderOptions options = testing::small_options();
  LiveFrames live(simulation, options, schedule, &live_out);
  simulation.add_observer(&writer);
  simulation.add_observer(&live);
  while (!simulation.finished()) simulation.step();
  writer.finish(simulation, "duration");
  live.finish(simulation, "duration");
  ASSERT_EQ(live_out.frames(), schedule.frame_count());
  ASSERT_GT(live_out.frames(), 15);

  const sim::Trace trace = sim::read_trace(dir.file("run.trace"));
  ASSERT_FALSE(trace.mission.empty());
  Renderer renderer(trace.header, options);
  for (std::size_t k = 0; k < live_out.frames_.size(); ++k) {
    const Image from_trace = renderer.render(trace, live_out.times_[k]);
    EXPECT_TRUE(from_trace == live_out.frames_[k]) << "frame " << k << " t=" << live_out.times_[k];
  }
}

}  // namespace
}  // namespace flotilla::render

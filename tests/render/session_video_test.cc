// A video rendered during a session's run (render::LiveVideo as a session::RunOutput) and a trace
// played back (render::render_trace): stop requests, progress in frames, notes and errors.
#include <gtest/gtest.h>

#include "engine/core/file_io.h"
#include "engine/session/run_session.h"
#include "render/live_frames.h"
#include "render/trace_playback.h"
#include "tests/render/render_fixtures.h"
#include "tests/support/source_paths.h"

namespace flotilla::render {
namespace {

struct Messages {
  std::vector<std::string> lines;
  std::vector<Progress> progress;
  JobControl control(const StopFlag* stop = nullptr) {
    JobControl c;
    c.stop = stop;
    c.report = [this](MessageKind kind, const std::string& text) {
      lines.push_back((kind == MessageKind::kDiagnostic ? "D: " : "E: ") + text);
    };
    c.progress = [this](const Progress& p) { progress.push_back(p); };
    return c;
  }
};

RenderJob small_job(const std::string& output, std::optional<double> at_s = {}) {
  RenderJobText t;
  t.output_path = output;
  t.at_s = at_s;
  t.size = "320x180";
  t.quality = "draft";
  t.speedup = 4.0;
  t.fps = 10;
  return make_render_job(t);
}

session::RunSettings planar_lake(double duration_s) {
  session::RunSettings s;
  s.scenario = test_support::source_dir() + "/worlds/lake.yaml";
  s.overrides.fidelity = world::Fidelity::kPlanar;
  s.overrides.duration_s = duration_s;
  return s;
}

TEST(SessionVideo, StillEndsTheRunOnceRendered) {
  testing::TempDir dir;
  session::RunSettings s = planar_lake(60.0);
  s.outputs.push_back(live_video(small_job(dir.file("still.png"), 2.0)));
  s.stop_when_outputs_done = true;
  Messages m;
  const session::RunResult r = session::run_session(s, m.control());
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_TRUE(m.lines.empty()) << m.lines.front();
  EXPECT_DOUBLE_EQ(r.summary.at("sim_time_s").get<double>(), 2.0);  // the sample at 2 s
  EXPECT_TRUE(read_file(dir.file("still.png")).has_value());
}

TEST(SessionVideo, ProgressIsInFramesAndAStopKeepsTheFramesSoFar) {
  testing::TempDir dir;
  session::RunSettings s = planar_lake(200.0);  // 501 frames at 4 s per video second, 10 fps
  const std::string path = dir.file("run.mp4");
  session::RunSession session(s);
  session.add_output(std::make_unique<LiveVideo>(small_job(path), session.simulation()));
  StopFlag stop;
  class StopAt : public sim::StepObserver {
   public:
    explicit StopAt(StopFlag* f) : f_(f) {}
    void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>&) override {
      if (sim.tick() == 1200) f_->request();  // 30 s
    }

   private:
    StopFlag* f_;
  } stop_at(&stop);
  session.add_observer(&stop_at);
  Messages m;
  const session::RunResult& r = session.run(m.control(&stop));
  EXPECT_EQ(r.exit_status, 130);
  // Frames of 0 .. 30 s, 0.4 s apart: 76.
  ASSERT_EQ(m.lines.size(), 2u);
  EXPECT_EQ(m.lines[0], "E: video '" + path + "' finalised with 76 frames");
  EXPECT_EQ(m.lines[1], "E: interrupted at t=30.000000 s; outputs kept");
  ASSERT_FALSE(m.progress.empty());
  EXPECT_DOUBLE_EQ(m.progress.back().total, 501.0);
  EXPECT_LE(m.progress.back().done, 76.0);
  EXPECT_GT(read_file(path).value_or("").size(), 1000u);
}

TEST(SessionVideo, StillAfterTheEndOfTheRunCannotStart) {
  testing::TempDir dir;
  session::RunSettings s = planar_lake(4.0);
  s.outputs.push_back(live_video(small_job(dir.file("late.png"), 9.0)));
  Messages m;
  EXPECT_EQ(session::run_session(s, m.control()).exit_status, 2);
  EXPECT_EQ(
      m.lines,
      (std::vector<std::string>{"E: --at 9.000000 s is after the end of the run (4.000000 s)"}));
}

TEST(TracePlayback, StopBeforeTheFirstFrame) {
  testing::TempDir dir;
  const std::string path = dir.file("t.mp4");
  StopFlag stop;
  stop.request();
  Messages m;
  EXPECT_EQ(render_trace(testing::small_trace(), "small.trace", small_job(path), m.control(&stop)),
            130);
  EXPECT_EQ(m.lines, (std::vector<std::string>{"E: interrupted; video '" + path +
                                               "' finalised with 0 frames"}));
}

TEST(TracePlayback, AllFramesWithProgress) {
  testing::TempDir dir;
  Messages m;
  const sim::Trace trace = testing::small_trace();
  EXPECT_EQ(render_trace(trace, "small.trace", small_job(dir.file("t.mp4")), m.control()), 0);
  EXPECT_TRUE(m.lines.empty());
  ASSERT_FALSE(m.progress.empty());
  EXPECT_DOUBLE_EQ(m.progress.back().done, m.progress.back().total);
  EXPECT_EQ(m.progress.size(), static_cast<std::size_t>(m.progress.back().total));
}

TEST(TracePlayback, Errors) {
  testing::TempDir dir;
  Messages m1;
  sim::Trace empty = testing::small_trace();
  empty.samples.clear();
  EXPECT_EQ(render_trace(empty, "e.trace", small_job(dir.file("t.mp4")), m1.control()), 2);
  EXPECT_EQ(m1.lines, (std::vector<std::string>{"E: trace 'e.trace' has no samples to render"}));
  Messages m2;
  EXPECT_EQ(render_trace_file(dir.file("none.trace"), small_job(dir.file("t.mp4")), m2.control()),
            2);
  ASSERT_EQ(m2.lines.size(), 2u);
  EXPECT_TRUE(m2.lines[0].starts_with("D: " + dir.file("none.trace") + ": error:")) << m2.lines[0];
  EXPECT_EQ(m2.lines[1], "E: cannot read trace '" + dir.file("none.trace") + "'");
  Messages m3;
  EXPECT_EQ(render_trace(testing::small_trace(), "small.trace", small_job(dir.file("x.png"), 99.0),
                         m3.control()),
            2);
  ASSERT_EQ(m3.lines.size(), 1u);
  EXPECT_TRUE(m3.lines[0].starts_with("E: --at 99.000000 s is outside the trace (")) << m3.lines[0];
}

}  // namespace
}  // namespace flotilla::render

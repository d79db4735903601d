// `flotilla render` and `flotilla run --video` end to end: PNG and MP4 from a trace and from a
// scenario, the video's frames/fps/duration, one-line errors with exit code 2, Ctrl-C finalising
// the video so far.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "engine/core/file_io.h"
#include "render/png_io.h"
#include "render/video_encoder.h"
#include "tests/render/render_fixtures.h"
#include "tests/support/cli.h"

namespace flotilla::render {
namespace {

using test_support::CliResult;

class CliRender : public ::testing::Test {
 protected:
  // Runs flotilla with `args` (shell-quoted) in the temporary folder.
  CliResult cli(const std::string& args) { return test_support::run_flotilla(args, dir_); }
  std::string path(const std::string& name) const { return dir_.file(name); }
  std::string trace() const { return "--trace '" + testing::small_trace_path() + "'"; }
  // Expects exit code 2 and exactly `message` on the last line of stderr.
  void expect_error(const std::string& args, const std::string& message) {
    const CliResult r = cli(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("flotilla: error: " + message + "\n"), std::string::npos) << args << "\n"
                                                                                   << r.err;
  }
  testing::TempDir dir_;
};

TEST_F(CliRender, StillFromATraceEqualsTheLibraryFrame) {
  const CliResult r = cli("render " + trace() + " --at 10 --size 320x180 -o still.png");
  ASSERT_EQ(r.code, 0) << r.err;
  const Image cli_frame = read_png(path("still.png"));
  const sim::Trace t = testing::small_trace();
  Renderer renderer(t.header, testing::small_options());
  Image lib = renderer.render(t, 10.0);
  for (std::size_t i = 3; i < lib.rgba.size(); i += 4) lib.rgba[i] = 255;  // PNG is RGB
  EXPECT_TRUE(cli_frame == lib);
}

TEST_F(CliRender, VideoFromATraceHasTheFramesOfItsSchedule) {
  const CliResult r =
      cli("render " + trace() + " --size 320x180 --fps 10 --speedup 2 --from 4 --to 14 -o a.mp4");
  ASSERT_EQ(r.code, 0) << r.err;
  const VideoInfo v = probe_video(path("a.mp4"));
  // 4 s to 14 s at 0.2 simulated seconds per frame, both ends: 51 frames, 5.1 s at 10 fps.
  EXPECT_EQ(v.decoded_frames, 51);
  EXPECT_EQ(v.stream_frames, 51);
  EXPECT_DOUBLE_EQ(v.fps, 10.0);
  EXPECT_NEAR(v.stream_duration_s, 5.1, 1e-9);
  EXPECT_NE(v.comment.find("simulated time = 4 s + 2 x video time"), std::string::npos)
      << v.comment;
}

TEST_F(CliRender, ScenarioIsSimulatedAndRendered) {
  const CliResult r = cli("render --duration 4 --fps 5 --speedup 1 --size 320x180 -o s.mp4");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(probe_video(path("s.mp4")).decoded_frames, 21);
}

TEST_F(CliRender, RunVideoIsTheSameShortcut) {
  const CliResult r = cli("run --duration 3 -q --video v.mp4");
  ASSERT_EQ(r.code, 0) << r.err;
  const VideoInfo v = probe_video(path("v.mp4"));
  EXPECT_EQ(v.width, 1280);
  EXPECT_EQ(v.height, 720);
  EXPECT_EQ(v.decoded_frames, 10);  // 0..3 s at 10 simulated seconds per video second, 30 fps
}

TEST_F(CliRender, StillDuringARunEqualsTheStillFromItsTrace) {
  ASSERT_EQ(cli("run --duration 8 -q --trace r.trace").code, 0);
  ASSERT_EQ(cli("render --duration 8 --at 5.5 --size 320x180 -o live.png").code, 0);
  ASSERT_EQ(cli("render --trace r.trace --at 5.5 --size 320x180 -o played.png").code, 0);
  EXPECT_EQ(read_file(path("live.png")), read_file(path("played.png")));
}

TEST_F(CliRender, BadInputIsAOneLineErrorWithExitCode2) {
  expect_error("render " + trace() + " --camera side -o a.mp4",
               "unknown camera 'side' (expected top, chase:BOAT or free)");
  expect_error("render " + trace() + " --camera chase:green -o a.mp4",
               "unknown boat 'green' for the chase camera (boats: red, blue)");
  expect_error("render " + trace() + " --size 0x0 -o a.mp4",
               "impossible frame size 0x0: width and height must be 16..8192 pixels");
  expect_error("render " + trace() + " -o /nonexistent-folder/a.mp4",
               "cannot write video '/nonexistent-folder/a.mp4': No such file or directory");
  expect_error("render " + trace() + " --at 3 -o /nonexistent-folder/a.png",
               "cannot write '/nonexistent-folder/a.png': No such file or directory");
  expect_error("render " + trace() + " --at 30 -o a.png",
               "--at 30.000000 s is outside the trace (0.000000 to 20.000000 s)");
  expect_error("render worlds/lake.yaml " + trace() + " -o a.mp4",
               "give a SCENARIO to simulate or --trace FILE to play back, not both");
  expect_error(
      "run --duration 1 --video run.avi",
      "cannot tell the output format of 'run.avi' (expected a name ending in .mp4 or .png)");
  // A trace of another format version.
  std::string text = read_file(testing::small_trace_path()).value();
  text.replace(text.find("\"version\":1"), 11, "\"version\":2");
  std::ofstream(path("v2.trace")) << text;
  const CliResult r = cli("render --trace v2.trace -o a.mp4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("v2.trace:1:1: error: trace format version 2 is not supported (this build "
                       "reads version 1)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("a.mp4")));
}

TEST_F(CliRender, CtrlCFinalisesTheVideoSoFar) {
  const std::string video = path("long.mp4");
  const std::string trace_path = testing::small_trace_path();
  // Interrupted once the video holds some frames.
  ASSERT_EQ(
      test_support::interrupt_flotilla(
          {"render", "--trace", trace_path, "--speedup", "0.01", "--size", "320x180", "-o", video},
          test_support::file_reaches(video, 100000), std::chrono::milliseconds(400 * 25)),
      130);
  const VideoInfo v = probe_video(video);
  EXPECT_GT(v.decoded_frames, 10);
  EXPECT_LT(v.decoded_frames, 60001);
  EXPECT_EQ(v.decoded_frames, v.stream_frames);
  EXPECT_EQ(v.decode_errors, 0);
}

}  // namespace
}  // namespace flotilla::render

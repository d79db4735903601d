// Every one-line error of a render job's options, by its text.
#include <gtest/gtest.h>

#include "render/render_error.h"
#include "render/render_job.h"
#include "render/renderer.h"
#include "tests/render/render_fixtures.h"

namespace flotilla::render {
namespace {

std::string job_error(const RenderJobText& t) {
  try {
    make_render_job(t);
  } catch (const RenderError& e) {
    return e.what();
  }
  return "(no error)";
}

RenderJobText video(const std::string& out = "run.mp4") {
  RenderJobText t;
  t.output_path = out;
  return t;
}

TEST(RenderJob, DefaultsAreAnMp4At720p) {
  const RenderJob j = make_render_job(video());
  EXPECT_EQ(j.kind, OutputKind::kMp4);
  EXPECT_EQ(j.render.width, 1280);
  EXPECT_EQ(j.render.height, 720);
  EXPECT_EQ(j.fps, 30);
  EXPECT_EQ(j.video.preset, "veryfast");
}

TEST(RenderJob, ErrorTexts) {
  RenderJobText t = video();
  t.camera = "side";
  EXPECT_EQ(job_error(t), "unknown camera 'side' (expected top, chase:BOAT or free)");
  t = video();
  t.camera = "chase:";
  EXPECT_EQ(job_error(t), "unknown camera 'chase:' (expected top, chase:BOAT or free)");
  t = video();
  t.size = "0x720";
  EXPECT_EQ(job_error(t), "impossible frame size 0x720: width and height must be 16..8192 pixels");
  t.size = "big";
  EXPECT_EQ(job_error(t), "impossible frame size 'big' (expected WIDTHxHEIGHT, e.g. 1280x720)");
  t.size = "1281x720";
  EXPECT_EQ(job_error(t),
            "impossible video size 1281x720: H.264 yuv420p needs an even width and height");
  EXPECT_EQ(job_error(video("run.avi")),
            "cannot tell the output format of 'run.avi' (expected a name ending in .mp4 or .png)");
  EXPECT_EQ(job_error(video("still.png")),
            "a PNG output is one frame: give its time with --at SECONDS");
  t = video();
  t.at_s = 3.0;
  EXPECT_EQ(job_error(t), "--at renders one frame: write it to a .png file, not a video");
  t = video();
  t.quality = "ultra";
  EXPECT_EQ(job_error(t), "unknown quality 'ultra' (expected draft, normal or high)");
  t = video();
  t.fps = 0;
  EXPECT_EQ(job_error(t), "--fps must be 1..240 frames per second");
  t = video();
  t.speedup = -1;
  EXPECT_EQ(job_error(t),
            "--speedup must be a positive number of simulated seconds per video second");
  t = video();
  t.from_s = 10;
  t.to_s = 5;
  EXPECT_EQ(job_error(t), "--from must not be after --to");
  t = video();
  t.backend = "vulkan";
  EXPECT_EQ(job_error(t), "unknown GL backend 'vulkan' (expected osmesa or egl)");
}

TEST(RenderJob, ScheduleIsClampedToTheRun) {
  RenderJobText t = video();
  t.from_s = 5;
  t.fps = 10;
  t.speedup = 2;
  const FrameSchedule s = make_schedule(make_render_job(t), 0.0, 15.0);
  EXPECT_EQ(s.from_s, 5.0);
  EXPECT_EQ(s.to_s, 15.0);
  EXPECT_EQ(s.frame_count(), 51);  // 10 s at 0.2 s per frame, both ends
  t.from_s = 20;
  try {
    make_schedule(make_render_job(t), 0.0, 15.0);
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(), "nothing to render: the run covers 0..15 s");
  }
}

TEST(RenderJob, UnwritableOutput) {
  try {
    check_output_writable("/nonexistent-folder/still.png");
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(),
                 "cannot write '/nonexistent-folder/still.png': No such file or directory");
  }
}

TEST(RenderJob, UnknownChaseBoatNamesTheBoats) {
  const sim::Trace trace = testing::small_trace();
  try {
    Renderer r(trace.header, testing::small_options("chase:green"));
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(), "unknown boat 'green' for the chase camera (boats: red, blue)");
  }
}

}  // namespace
}  // namespace flotilla::render

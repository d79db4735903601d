// The MP4 writer, read back with libavformat and decoded with libavcodec: frame count, frame rate,
// duration; the same frames give the same bytes; a video closed early (an interrupted export)
// still plays up to its last frame.
#include <gtest/gtest.h>

#include "engine/core/file_io.h"
#include "render/render_error.h"
#include "render/video_encoder.h"
#include "tests/render/render_fixtures.h"

namespace flotilla::render {
namespace {

Image synthetic_frame(int w, int h, int k) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>((x + 3 * k) & 255);
      p[1] = static_cast<std::uint8_t>((y * 2) & 255);
      p[2] = static_cast<std::uint8_t>(((x / 16 + y / 16 + k) % 2) * 200);
      p[3] = 255;
    }
  }
  return img;
}

VideoSettings small_video(int fps) {
  VideoSettings s;
  s.width = 320;
  s.height = 180;
  s.fps = fps;
  return s;
}

TEST(Video, FramesFpsAndDurationReadBack) {
  testing::TempDir dir;
  const std::string path = dir.file("a.mp4");
  {
    VideoEncoder enc(path, small_video(30));
    for (int k = 0; k < 45; ++k) enc.add_frame(synthetic_frame(320, 180, k));
    enc.finish();
    EXPECT_EQ(enc.frames(), 45);
  }
  const VideoInfo info = probe_video(path);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.height, 180);
  EXPECT_DOUBLE_EQ(info.fps, 30.0);
  EXPECT_EQ(info.stream_frames, 45);
  EXPECT_EQ(info.decoded_frames, 45);
  EXPECT_EQ(info.decode_errors, 0);
  EXPECT_NEAR(info.stream_duration_s, 1.5, 1e-9);
  EXPECT_NEAR(info.duration_s, 1.5, 1.0 / 30.0);
}

TEST(Video, OtherFrameRate) {
  testing::TempDir dir;
  const std::string path = dir.file("b.mp4");
  {
    VideoEncoder enc(path, small_video(24));
    for (int k = 0; k < 12; ++k) enc.add_frame(synthetic_frame(320, 180, k));
  }  // finished by the destructor
  const VideoInfo info = probe_video(path);
  EXPECT_DOUBLE_EQ(info.fps, 24.0);
  EXPECT_EQ(info.decoded_frames, 12);
  EXPECT_NEAR(info.stream_duration_s, 0.5, 1e-9);
}

TEST(Video, ThreadedEncoderKeepsOrderAndCount) {
  testing::TempDir dir;
  const std::string path = dir.file("c.mp4");
  {
    ThreadedVideoEncoder enc(path, small_video(30), 2);
    for (int k = 0; k < 40; ++k) {
      Image buf = enc.take_buffer();
      buf = synthetic_frame(320, 180, k);
      enc.submit(std::move(buf));
    }
    enc.finish();
    EXPECT_EQ(enc.frames_submitted(), 40);
  }
  EXPECT_EQ(probe_video(path).decoded_frames, 40);
}

TEST(Video, InterruptedExportStillPlays) {
  testing::TempDir dir;
  const std::string path = dir.file("d.mp4");
  {
    ThreadedVideoEncoder enc(path, small_video(30));
    for (int k = 0; k < 17; ++k) enc.submit(synthetic_frame(320, 180, k));
    // Destroyed without finish(), as when an export stops on an error or Ctrl-C.
  }
  const VideoInfo info = probe_video(path);
  EXPECT_EQ(info.decoded_frames, 17);
  EXPECT_EQ(info.decode_errors, 0);
}

TEST(Video, SameFramesGiveSameBytes) {
  testing::TempDir dir;
  for (const char* name : {"e1.mp4", "e2.mp4"}) {
    ThreadedVideoEncoder enc(dir.file(name), small_video(30));
    for (int k = 0; k < 20; ++k) enc.submit(synthetic_frame(320, 180, k));
    enc.finish();
  }
  const auto a = read_file(dir.file("e1.mp4")), b = read_file(dir.file("e2.mp4"));
  ASSERT_TRUE(a && b);
  EXPECT_TRUE(*a == *b);
}

TEST(Video, ErrorsAreOneLine) {
  try {
    VideoEncoder enc("/nonexistent-folder/x.mp4", small_video(30));
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(),
                 "cannot write video '/nonexistent-folder/x.mp4': No such file or directory");
  }
  VideoSettings odd = small_video(30);
  odd.width = 321;
  try {
    VideoEncoder enc("/tmp/never.mp4", odd);
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(), "a video needs an even width and height (yuv420p), not 321x180");
  }
  testing::TempDir dir;
  VideoEncoder enc(dir.file("f.mp4"), small_video(30));
  try {
    enc.add_frame(Image(64, 64));
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(), "a frame of 64x64 does not fit a video of 320x180");
  }
  EXPECT_FALSE(h264_encoder_name().empty());
}

}  // namespace
}  // namespace flotilla::render

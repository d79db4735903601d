// The two frame outputs.
#include "render/frame_output.h"

#include "render/png_io.h"
#include "render/render_job.h"

namespace flotilla::render {
namespace {

class VideoOutput : public FrameOutput {
 public:
  VideoOutput(const std::string& path, const VideoSettings& s) : encoder_(path, s) {}
  Image take_buffer() override { return encoder_.take_buffer(); }
  void put(Image frame, std::int64_t /*index*/, double /*time_s*/) override {
    encoder_.submit(std::move(frame));
  }
  void finish() override { encoder_.finish(); }
  std::int64_t frames() const override { return encoder_.frames_submitted(); }

 private:
  ThreadedVideoEncoder encoder_;
};

class PngOutput : public FrameOutput {
 public:
  explicit PngOutput(const std::string& path) : path_(path) { check_output_writable(path); }
  Image take_buffer() override { return Image(); }
  void put(Image frame, std::int64_t /*index*/, double /*time_s*/) override {
    if (frames_ == 0) write_png(path_, frame);
    ++frames_;
  }
  void finish() override {}
  std::int64_t frames() const override { return frames_; }

 private:
  std::string path_;
  std::int64_t frames_ = 0;
};

}  // namespace

std::unique_ptr<FrameOutput> make_video_output(const std::string& path,
                                               const VideoSettings& settings) {
  return std::make_unique<VideoOutput>(path, settings);
}

std::unique_ptr<FrameOutput> make_png_output(const std::string& path) {
  return std::make_unique<PngOutput>(path);
}

}  // namespace flotilla::render

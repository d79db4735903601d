// Where rendered frames go: an MP4 encoded on its own thread (the renderer draws frame k+1 while
// frame k is encoded) or one PNG. The same object serves a recorded trace and a live run.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "render/image.h"
#include "render/video_encoder.h"

namespace flotilla::render {

class FrameOutput {
 public:
  virtual ~FrameOutput() = default;
  // An image to render the next frame into (may block while the encoder catches up).
  virtual Image take_buffer() = 0;
  // Frame `index`, showing simulated time t. Throws RenderError.
  virtual void put(Image frame, std::int64_t index, double time_s) = 0;
  // Completes the file (an interrupted export too: the video plays up to its last frame).
  virtual void finish() = 0;
  virtual std::int64_t frames() const = 0;
};

// Opens the MP4 now (throws RenderError when it cannot be written).
std::unique_ptr<FrameOutput> make_video_output(const std::string& path,
                                               const VideoSettings& settings);
// Writes the first frame it gets to `path` as PNG (checked writable now).
std::unique_ptr<FrameOutput> make_png_output(const std::string& path);

}  // namespace flotilla::render

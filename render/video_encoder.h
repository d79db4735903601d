// MP4 (H.264, yuv420p) through libavcodec/libavformat in-process (libx264 when present). Frame k
// has presentation time k / fps and lasts 1 / fps, so the container reports the right frame rate
// and duration. A video is finalised (trailer written) by finish() or by the destructor, so an
// export stopped early (Ctrl-C, an error) still plays up to its last frame.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"

namespace flotilla::render {

struct VideoSettings {
  int width = 1280, height = 720;  // even (yuv420p)
  int fps = 30;
  std::string preset = "veryfast";  // x264 preset
  int crf = 23;                     // x264 constant rate factor: 0 lossless .. 51 worst
  int threads = 0;                  // encoder threads; 0: the encoder's choice
  std::string comment;              // container metadata (e.g. the simulated-time mapping)
};

// "libx264" when libavcodec has it, else the name of another H.264 encoder, "" when none.
std::string h264_encoder_name();

class VideoEncoder {
 public:
  // Opens `path` for writing. Throws RenderError ("cannot write video 'path': reason", or an odd
  // size, or no H.264 encoder).
  VideoEncoder(const std::string& path, const VideoSettings& settings);
  ~VideoEncoder();  // finishes when finish() was not called; never throws
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Appends one frame (its size must be the settings' size). Throws RenderError.
  void add_frame(const Image& frame);
  // Drains the encoder and writes the trailer; later calls do nothing. Throws RenderError.
  void finish();
  std::int64_t frames() const { return frames_; }

 private:
  struct Av;
  std::unique_ptr<Av> av_;
  std::string path_;
  int width_ = 0, height_ = 0;
  std::int64_t frames_ = 0;
  bool finished_ = false;
};

// A VideoEncoder on its own thread: the caller renders frame k+1 while frame k is encoded.
// Frames go through a small queue of recycled images, in order.
class ThreadedVideoEncoder {
 public:
  ThreadedVideoEncoder(const std::string& path, const VideoSettings& settings, int queue_size = 3);
  ~ThreadedVideoEncoder();  // finishes; never throws
  ThreadedVideoEncoder(const ThreadedVideoEncoder&) = delete;
  ThreadedVideoEncoder& operator=(const ThreadedVideoEncoder&) = delete;

  // An image to render the next frame into (a recycled one when there is one).
  Image take_buffer();
  // Queues a frame for encoding; blocks while queue_size frames wait. Rethrows an error of the
  // encoding thread.
  void submit(Image frame);
  // Waits for every queued frame, then finishes the video. Rethrows an encoding error.
  void finish();
  std::int64_t frames_submitted() const { return submitted_; }

 private:
  void run();
  VideoEncoder encoder_;
  const int queue_size_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Image> pending_;
  std::vector<Image> free_;
  bool closing_ = false;
  bool finished_ = false;
  std::exception_ptr error_;
  std::int64_t submitted_ = 0;
  std::thread thread_;
};

// What a video file holds, read back with libavformat, every frame decoded with libavcodec.
struct VideoInfo {
  std::string codec;         // "h264"
  std::string pixel_format;  // "yuv420p"
  int width = 0, height = 0;
  double fps = 0.0;                 // the stream's average frame rate
  double duration_s = 0.0;          // the container's duration
  double stream_duration_s = 0.0;   // the video stream's duration
  std::int64_t stream_frames = 0;   // the stream's frame count (mp4: from its index)
  std::int64_t decoded_frames = 0;  // frames that decoded without error
  std::int64_t decode_errors = 0;   // packets the decoder refused
  std::string comment;              // the container's comment metadata
};
// Throws RenderError when the file cannot be opened or has no video stream.
VideoInfo probe_video(const std::string& path);

}  // namespace flotilla::render

// What one `flotilla render` (or `flotilla run --video`) produces, from its command-line text:
// the output kind, frame size, camera, frame times and encoder quality, checked before any work so
// bad input gives a one-line RenderError.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "render/frame_output.h"
#include "render/frame_schedule.h"
#include "render/renderer.h"
#include "render/video_encoder.h"

namespace flotilla::render {

enum class OutputKind { kPng, kMp4 };

struct RenderJob {
  std::string output_path;
  OutputKind kind = OutputKind::kMp4;
  std::optional<double> at_s;    // a still: the one simulated time
  std::optional<double> from_s;  // default: the run's start
  std::optional<double> to_s;    // default: the run's end
  int fps = 30;
  double speedup = 10.0;  // simulated seconds per video second
  RenderOptions render;
  VideoSettings video;
};

// The text options of a job, as typed.
struct RenderJobText {
  std::string output_path;
  std::optional<double> at_s, from_s, to_s;
  int fps = 30;
  double speedup = 10.0;
  std::string size = "1280x720";
  std::string camera = "top";
  std::string quality = "normal";
  std::string backend = "osmesa";
};

// Checks and converts. Throws RenderError with a one-line reason: an output that is neither .png
// nor .mp4, a PNG without --at or a video with --at, an impossible size, an odd video size, an
// unknown camera, quality or backend, fps or speedup out of range, --from after --to.
RenderJob make_render_job(const RenderJobText& text);

// "WxH" -> width, height (each 16..8192). Throws RenderError.
std::pair<int, int> parse_size(const std::string& text);

// Quality names: "draft" (x264 ultrafast, CRF 28), "normal" (veryfast, CRF 23, the default),
// "high" (medium, CRF 18, 4x multisampling). Throws RenderError for another name.
void apply_quality(const std::string& name, RenderOptions* render, VideoSettings* video);

// The frames of a video job over a run whose records span [start_s, end_s]: --from/--to clamped
// to the run. Throws RenderError when the range is empty.
FrameSchedule make_schedule(const RenderJob& job, double start_s, double end_s);

// Where the frames of `schedule` go: the job's PNG, or its MP4 with the time mapping as comment.
// Throws RenderError when the file cannot be written.
std::unique_ptr<FrameOutput> make_frame_output(const RenderJob& job, const FrameSchedule& schedule);

// Makes sure `path` can be created (or overwritten) before a long export starts. Throws
// RenderError("cannot write 'path': reason").
void check_output_writable(const std::string& path);

}  // namespace flotilla::render

// Render job checking.
#include "render/render_job.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "engine/core/file_io.h"
#include "render/render_error.h"

namespace flotilla::render {

std::pair<int, int> parse_size(const std::string& text) {
  const std::size_t x = text.find('x');
  auto number = [](const std::string& s, int* out) {
    if (s.empty() || s.size() > 6) return false;
    for (char c : s) {
      if (c < '0' || c > '9') return false;
    }
    *out = std::stoi(s);
    return true;
  };
  int w = 0, h = 0;
  if (x == std::string::npos || !number(text.substr(0, x), &w) || !number(text.substr(x + 1), &h)) {
    throw RenderError("impossible frame size '" + text +
                      "' (expected WIDTHxHEIGHT, e.g. 1280x720)");
  }
  if (w < 16 || h < 16 || w > 8192 || h > 8192) {
    throw RenderError("impossible frame size " + text +
                      ": width and height must be 16..8192 pixels");
  }
  return {w, h};
}

void apply_quality(const std::string& name, RenderOptions* render, VideoSettings* video) {
  if (name == "draft") {
    video->preset = "ultrafast";
    video->crf = 28;
    render->msaa_samples = 0;
  } else if (name == "normal") {
    video->preset = "veryfast";
    video->crf = 23;
    render->msaa_samples = 0;
  } else if (name == "high") {
    video->preset = "medium";
    video->crf = 18;
    render->msaa_samples = 4;
  } else {
    throw RenderError("unknown quality '" + name + "' (expected draft, normal or high)");
  }
}

RenderJob make_render_job(const RenderJobText& t) {
  RenderJob job;
  job.output_path = t.output_path;
  const std::string ext = file_extension(t.output_path);
  if (ext == "png") {
    job.kind = OutputKind::kPng;
  } else if (ext == "mp4") {
    job.kind = OutputKind::kMp4;
  } else {
    throw RenderError("cannot tell the output format of '" + t.output_path +
                      "' (expected a name ending in .mp4 or .png)");
  }
  if (job.kind == OutputKind::kPng && !t.at_s) {
    throw RenderError("a PNG output is one frame: give its time with --at SECONDS");
  }
  if (job.kind == OutputKind::kMp4 && t.at_s) {
    throw RenderError("--at renders one frame: write it to a .png file, not a video");
  }
  const auto [w, h] = parse_size(t.size);
  job.render.width = w;
  job.render.height = h;
  if (job.kind == OutputKind::kMp4 && (w % 2 != 0 || h % 2 != 0)) {
    throw RenderError("impossible video size " + t.size +
                      ": H.264 yuv420p needs an even width and height");
  }
  job.render.camera = parse_camera(t.camera);
  job.render.backend = parse_gl_backend(t.backend);
  apply_quality(t.quality, &job.render, &job.video);
  if (t.fps < 1 || t.fps > 240) throw RenderError("--fps must be 1..240 frames per second");
  if (!(t.speedup > 0.0) || !std::isfinite(t.speedup)) {
    throw RenderError("--speedup must be a positive number of simulated seconds per video second");
  }
  for (const auto& [name, v] :
       {std::pair{"--at", t.at_s}, std::pair{"--from", t.from_s}, std::pair{"--to", t.to_s}}) {
    if (v && (!std::isfinite(*v) || *v < 0.0)) {
      throw RenderError(std::string(name) + " must be a time in seconds, 0 or more");
    }
  }
  if (t.from_s && t.to_s && *t.from_s > *t.to_s) {
    throw RenderError("--from must not be after --to");
  }
  job.at_s = t.at_s;
  job.from_s = t.from_s;
  job.to_s = t.to_s;
  job.fps = t.fps;
  job.speedup = t.speedup;
  job.video.width = w;
  job.video.height = h;
  job.video.fps = t.fps;
  check_render_options(job.render);
  return job;
}

FrameSchedule make_schedule(const RenderJob& job, double start_s, double end_s) {
  FrameSchedule s;
  s.fps = job.fps;
  s.speedup = job.speedup;
  s.from_s = std::max(start_s, job.from_s.value_or(start_s));
  s.to_s = std::min(end_s, job.to_s.value_or(end_s));
  if (s.from_s > s.to_s) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "nothing to render: the run covers %.3g..%.3g s", start_s,
                  end_s);
    throw RenderError(buf);
  }
  check_schedule(s);
  return s;
}

std::unique_ptr<FrameOutput> make_frame_output(const RenderJob& job,
                                               const FrameSchedule& schedule) {
  if (job.kind == OutputKind::kPng) return make_png_output(job.output_path);
  VideoSettings settings = job.video;
  settings.comment = video_comment(schedule);
  return make_video_output(job.output_path, settings);
}

void check_output_writable(const std::string& path) {
  const bool existed = std::filesystem::exists(path);
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (f == nullptr) throw RenderError("cannot write '" + path + "': " + std::strerror(errno));
  std::fclose(f);
  if (!existed) std::filesystem::remove(path);
}

}  // namespace flotilla::render

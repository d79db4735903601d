// Frame times.
#include "render/frame_schedule.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/render_error.h"

namespace flotilla::render {

std::int64_t FrameSchedule::frame_count() const {
  if (!(to_s >= from_s)) return 0;
  // A tiny slack so that a `to` on the frame grid includes its frame despite rounding.
  return static_cast<std::int64_t>(std::floor((to_s - from_s) / step_s() + 1e-9)) + 1;
}

std::string video_comment(const FrameSchedule& s) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "flotilla: simulated time = %.6g s + %.6g x video time (%d fps, %lld frames from "
                "%.6g s to %.6g s)",
                s.from_s, s.speedup, s.fps, static_cast<long long>(s.frame_count()), s.from_s,
                s.time_of(std::max<std::int64_t>(0, s.frame_count() - 1)));
  return buf;
}

void check_schedule(const FrameSchedule& s) {
  if (s.fps < 1 || s.fps > 240) throw RenderError("--fps must be 1..240 frames per second");
  if (!(s.speedup > 0.0 && std::isfinite(s.speedup))) {
    throw RenderError("--speedup must be a positive number of simulated seconds per video second");
  }
  if (!std::isfinite(s.from_s) || !std::isfinite(s.to_s)) {
    throw RenderError("--from and --to must be finite times in seconds");
  }
}

}  // namespace flotilla::render

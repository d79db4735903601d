// Frame times.
#include "render/frame_schedule.h"

#include <cmath>

#include "render/render_error.h"

namespace flotilla::render {

std::int64_t FrameSchedule::frame_count() const {
  if (!(to_s >= from_s)) return 0;
  // A tiny slack so that a `to` on the frame grid includes its frame despite rounding.
  return static_cast<std::int64_t>(std::floor((to_s - from_s) / step_s() + 1e-9)) + 1;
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

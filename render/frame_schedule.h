// Which simulated times become video frames: frame k shows t = from + k * speedup / fps, for every
// such t <= to. The video then lasts frame_count / fps seconds.
#pragma once

#include <cstdint>
#include <string>

namespace flotilla::render {

struct FrameSchedule {
  double from_s = 0.0;
  double to_s = 0.0;
  int fps = 30;
  double speedup = 10.0;  // simulated seconds per video second

  double step_s() const { return speedup / static_cast<double>(fps); }
  std::int64_t frame_count() const;  // 0 when to < from
  double time_of(std::int64_t frame) const {
    return from_s + static_cast<double>(frame) * step_s();
  }
};

// The container comment that maps video time to simulated time, e.g. "flotilla: simulated time
// = 0 s + 10 x video time (30 fps, 301 frames from 0 s to 300 s)".
std::string video_comment(const FrameSchedule& schedule);

// Throws RenderError: fps not in (0, 240], speedup not > 0, or from/to not finite.
void check_schedule(const FrameSchedule& schedule);

}  // namespace flotilla::render

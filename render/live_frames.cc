// Rendering frames as the run reaches them.
#include "render/live_frames.h"

namespace flotilla::render {

LiveFrames::LiveFrames(const sim::Simulation& sim, const RenderOptions& options,
                       const FrameSchedule& schedule, FrameOutput* output)
    : recorder_(sim),
      renderer_(recorder_.trace().header, options),
      schedule_(schedule),
      output_(output) {
  render_due();
}

void LiveFrames::on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& events) {
  recorder_.on_step(sim, events);
  render_due();
}

void LiveFrames::finish(const sim::Simulation& sim, const std::string& reason) {
  recorder_.finish(sim, reason);
  finished_ = true;
  render_due();
}

void LiveFrames::render_due() {
  const double latest = recorder_.latest_sample_s();
  bool rendered = false;
  while (!done()) {
    const double t = schedule_.time_of(next_);
    // Before the end, a frame waits for a sample at or after its time (the same two samples a
    // recorded trace interpolates between); at the end the last sample is all there is.
    if (t > latest && !finished_) break;
    if (t > latest && finished_) {
      next_ = schedule_.frame_count();  // the run ended before these frames
      break;
    }
    Image frame = output_->take_buffer();
    renderer_.render(recorder_.trace(), t, &frame);
    output_->put(std::move(frame), next_, t);
    ++next_;
    rendered = true;
  }
  if (rendered) {
    const double keep_from = schedule_.time_of(next_) - renderer_.options().trail_s;
    recorder_.drop_samples_before(keep_from);
  }
}

}  // namespace flotilla::render

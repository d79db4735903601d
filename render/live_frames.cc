// Rendering frames as the run reaches them.
#include "render/live_frames.h"

#include "engine/core/diagnostics.h"
#include "render/render_error.h"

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

namespace {

FrameSchedule live_schedule(const RenderJob& job, double duration_s) {
  FrameSchedule schedule;
  if (!job.at_s) return make_schedule(job, 0.0, duration_s);
  if (*job.at_s > duration_s) {
    throw RenderError("--at " + std::to_string(*job.at_s) + " s is after the end of the run (" +
                      std::to_string(duration_s) + " s)");
  }
  schedule.from_s = schedule.to_s = *job.at_s;
  return schedule;
}

}  // namespace

LiveVideo::LiveVideo(const RenderJob& job, const sim::Simulation& sim) : path_(job.output_path) {
  try {
    const FrameSchedule schedule = live_schedule(job, sim.scenario().sim.duration_s);
    output_ = make_frame_output(job, schedule);
    frames_ = std::make_unique<LiveFrames>(sim, job.render, schedule, output_.get());
  } catch (const LoadError& e) {
    throw session::SetupError("cannot load the boat models to render", {e.what()});
  } catch (const RenderError& e) {
    throw session::SetupError(e.what());
  }
}

void LiveVideo::on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& events) {
  try {
    frames_->on_step(sim, events);
  } catch (const RenderError& e) {
    throw session::OutputError(e.what());
  }
}

std::optional<Progress> LiveVideo::progress() const {
  return Progress{static_cast<double>(frames_->frames_done()),
                  static_cast<double>(frames_->frame_count())};
}

void LiveVideo::finish(const sim::Simulation& sim, const sim::EndReason& end, bool completed) {
  try {
    if (completed) frames_->finish(sim, end.text());
    output_->finish();
  } catch (const std::exception& e) {
    throw session::OutputError(e.what());
  }
}

std::string LiveVideo::end_note(const sim::EndReason& end) const {
  if (end.kind != sim::EndKind::kInterrupted) return {};
  return "video '" + path_ + "' finalised with " + std::to_string(output_->frames()) + " frames";
}

session::OutputFactory live_video(const RenderJob& job) {
  return [job](const sim::Simulation& sim) { return std::make_unique<LiveVideo>(job, sim); };
}

}  // namespace flotilla::render

// Frames rendered during a run: an observer that records the run in memory (LiveTraceRecorder) and
// renders each scheduled frame as soon as the run has a sample at or after its time, so the frame
// equals the one rendered later from the recorded trace. Frames go to a FrameOutput. LiveVideo is
// the same as an output of a session::RunSession (`flotilla run --video`, `flotilla render
// SCENARIO`).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "engine/session/run_session.h"
#include "render/frame_output.h"
#include "render/frame_schedule.h"
#include "render/live_trace.h"
#include "render/render_job.h"
#include "render/renderer.h"

namespace flotilla::render {

class LiveFrames : public sim::StepObserver {
 public:
  // `schedule` frame times (to_s at most the run's duration); `output` gets every frame in order.
  // Throws what Renderer's constructor throws.
  LiveFrames(const sim::Simulation& sim, const RenderOptions& options,
             const FrameSchedule& schedule, FrameOutput* output);

  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& events) override;
  // Records the end and renders the frames still due (up to the run's last sample).
  void finish(const sim::Simulation& sim, const std::string& reason);

  bool done() const { return next_ >= schedule_.frame_count(); }
  std::int64_t frames_done() const { return next_; }
  std::int64_t frame_count() const { return schedule_.frame_count(); }
  const sim::Trace& trace() const { return recorder_.trace(); }

 private:
  void render_due();
  LiveTraceRecorder recorder_;
  Renderer renderer_;
  FrameSchedule schedule_;
  FrameOutput* output_;
  std::int64_t next_ = 0;
  bool finished_ = false;
};

// A video (or, with --at, a still) of a session's run, rendered as the run goes.
class LiveVideo : public session::RunOutput {
 public:
  // Throws session::SetupError: --at after the end of the run, an output that cannot be written,
  // boat models that cannot be loaded.
  LiveVideo(const RenderJob& job, const sim::Simulation& sim);

  void on_step(const sim::Simulation& sim, const std::vector<sim::SimEvent>& events) override;
  std::optional<Progress> progress() const override;
  bool done() const override { return frames_->done(); }
  // After a normal end the frames still due are rendered; an interrupted or failed run's video is
  // closed as it is, and plays up to its last frame.
  void finish(const sim::Simulation& sim, const sim::EndReason& end, bool completed) override;
  std::string end_note(const sim::EndReason& end) const override;

  std::int64_t frames_written() const { return output_->frames(); }

 private:
  std::string path_;
  std::unique_ptr<FrameOutput> output_;
  std::unique_ptr<LiveFrames> frames_;
};

// For session::RunSettings::outputs.
session::OutputFactory live_video(const RenderJob& job);

}  // namespace flotilla::render

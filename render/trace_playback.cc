// Trace playback into frames: schedule, renderer, output, the frame loop, the teardown that keeps
// the frames written so far.
#include "render/trace_playback.h"

#include <memory>

#include "engine/core/diagnostics.h"
#include "engine/core/file_io.h"
#include "engine/sim/trace_reader.h"
#include "render/render_error.h"
#include "render/renderer.h"

namespace flotilla::render {

void resolve_model_paths(const std::string& trace_path, sim::TraceHeader* header) {
  for (sim::TraceBoat& b : header->boats) {
    if (b.model_path.empty() || b.model_path.starts_with(kBuiltinPrefix) ||
        b.model_path.starts_with("/") || file_exists(b.model_path)) {
      continue;
    }
    for (const std::string& candidate :
         {resolve_relative(trace_path, b.model_path), std::string(kBuiltinPrefix) + b.model_path}) {
      if (file_exists(candidate)) {
        b.model_path = candidate;
        break;
      }
    }
  }
}

int render_trace_file(const std::string& trace_path, const RenderJob& job,
                      const JobControl& control) {
  sim::Trace trace;
  try {
    trace = sim::read_trace(trace_path);
  } catch (const LoadError& e) {
    control.diagnostic(e.what());
    control.error("cannot read trace '" + trace_path + "'");
    return exit_status::kBadInput;
  }
  resolve_model_paths(trace_path, &trace.header);
  return render_trace(trace, trace_path, job, control);
}

int render_trace(const sim::Trace& trace, const std::string& name, const RenderJob& job,
                 const JobControl& control) {
  if (trace.samples.empty()) {
    control.error("trace '" + name + "' has no samples to render");
    return exit_status::kBadInput;
  }
  const double start = trace.samples.front().time_s, end = trace.samples.back().time_s;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<FrameOutput> output;
  FrameSchedule schedule;
  try {
    if (job.at_s) {
      if (*job.at_s < start || *job.at_s > end) {
        throw RenderError("--at " + std::to_string(*job.at_s) + " s is outside the trace (" +
                          std::to_string(start) + " to " + std::to_string(end) + " s)");
      }
      schedule.from_s = schedule.to_s = *job.at_s;
    } else {
      schedule = make_schedule(job, start, end);
    }
    renderer = std::make_unique<Renderer>(trace.header, job.render);
    output = make_frame_output(job, schedule);
  } catch (const LoadError& e) {
    control.diagnostic(e.what());
    control.error("cannot load the boat models of trace '" + name + "'");
    return exit_status::kBadInput;
  } catch (const RenderError& e) {
    control.error(e.what());
    return exit_status::kBadInput;
  }

  const std::int64_t count = schedule.frame_count();
  int code = exit_status::kOk;
  try {
    for (std::int64_t k = 0; k < count; ++k) {
      if (control.stop_requested()) {
        code = exit_status::kInterrupted;
        break;
      }
      Image frame = output->take_buffer();
      renderer->render(trace, schedule.time_of(k), &frame);
      output->put(std::move(frame), k, schedule.time_of(k));
      control.progress_to(static_cast<double>(k + 1), static_cast<double>(count));
    }
  } catch (const RenderError& e) {
    control.error(e.what());
    code = exit_status::kBadInput;
  }
  try {
    output->finish();
  } catch (const RenderError& e) {
    control.error(e.what());
    if (code == exit_status::kOk) code = exit_status::kBadInput;
  }
  if (code == exit_status::kInterrupted) {
    control.error("interrupted; video '" + job.output_path + "' finalised with " +
                  std::to_string(output->frames()) + " frames");
  }
  return code;
}

}  // namespace flotilla::render

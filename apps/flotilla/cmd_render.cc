// `flotilla render`: frames of a run as an MP4 (H.264) or, with --at, one PNG. From a scenario
// (simulated and rendered in one go) or from a recorded trace (--trace, played back without
// simulating). Ctrl-C finalises the video so far. Rendering options: docs/rendering.md.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "apps/flotilla/cli_options.h"
#include "apps/flotilla/command_registry.h"
#include "apps/flotilla/progress_bar.h"
#include "apps/flotilla/run_scenario.h"
#include "engine/core/diagnostics.h"
#include "engine/core/file_io.h"
#include "engine/sim/trace_reader.h"
#include "render/frame_output.h"
#include "render/render_error.h"
#include "render/renderer.h"

namespace flotilla::cli {
namespace {

std::atomic<bool> g_render_interrupted{false};
extern "C" void on_render_sigint(int /*signal*/) {
  g_render_interrupted.store(true);
}

struct RenderCommand {
  std::string scenario;
  std::string trace_path;
  render::RenderJobText job;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string fidelity;
  bool quiet = false;
};

// A relative model path of a trace that does not exist from here is looked for next to the trace,
// then among the built-in models (a trace recorded elsewhere still finds the shipped boats).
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

// Plays a recorded trace back into frames.
int render_trace(const std::string& trace_path, const render::RenderJob& job, bool quiet) {
  sim::Trace trace;
  try {
    trace = sim::read_trace(trace_path);
  } catch (const LoadError& e) {
    std::cerr << e.what() << "\n";
    report_error("cannot read trace '" + trace_path + "'");
    return 2;
  }
  if (trace.samples.empty()) {
    report_error("trace '" + trace_path + "' has no samples to render");
    return 2;
  }
  resolve_model_paths(trace_path, &trace.header);
  const double start = trace.samples.front().time_s, end = trace.samples.back().time_s;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<render::FrameOutput> output;
  render::FrameSchedule schedule;
  try {
    if (job.at_s) {
      if (*job.at_s < start || *job.at_s > end) {
        throw render::RenderError("--at " + std::to_string(*job.at_s) +
                                  " s is outside the trace (" + std::to_string(start) + " to " +
                                  std::to_string(end) + " s)");
      }
      schedule.from_s = schedule.to_s = *job.at_s;
    } else {
      schedule = render::make_schedule(job, start, end);
    }
    renderer = std::make_unique<render::Renderer>(trace.header, job.render);
    if (job.kind == render::OutputKind::kPng) {
      output = render::make_png_output(job.output_path);
    } else {
      render::VideoSettings settings = job.video;
      settings.comment = render::video_comment(schedule);
      output = render::make_video_output(job.output_path, settings);
    }
  } catch (const LoadError& e) {
    std::cerr << e.what() << "\n";
    report_error("cannot load the boat models of trace '" + trace_path + "'");
    return 2;
  } catch (const render::RenderError& e) {
    report_error(e.what());
    return 2;
  }

  g_render_interrupted.store(false);
  auto previous = std::signal(SIGINT, on_render_sigint);
  ProgressBar bar(!quiet && isatty(STDERR_FILENO), "rendering", " frames/s");
  const std::int64_t count = schedule.frame_count();
  int code = 0;
  try {
    for (std::int64_t k = 0; k < count; ++k) {
      if (g_render_interrupted.load()) {
        code = 130;
        break;
      }
      render::Image frame = output->take_buffer();
      renderer->render(trace, schedule.time_of(k), &frame);
      output->put(std::move(frame), k, schedule.time_of(k));
      bar.update(static_cast<double>(k + 1), static_cast<double>(count));
    }
  } catch (const render::RenderError& e) {
    report_error(e.what());
    code = 2;
  }
  bar.finish();
  std::signal(SIGINT, previous);
  try {
    output->finish();
  } catch (const render::RenderError& e) {
    report_error(e.what());
    if (code == 0) code = 2;
  }
  if (code == 130) {
    report_error("interrupted; video '" + job.output_path + "' finalised with " +
                 std::to_string(output->frames()) + " frames");
  }
  return code;
}

int render_command(const RenderCommand& c) {
  render::RenderJob job;
  try {
    if (!c.trace_path.empty() && !c.scenario.empty()) {
      throw render::RenderError(
          "give a SCENARIO to simulate or --trace FILE to play back, not both");
    }
    job = render::make_render_job(c.job);
  } catch (const render::RenderError& e) {
    report_error(e.what());
    return 2;
  }
  if (!c.trace_path.empty()) {
    if (c.seed || c.duration_s || !c.fidelity.empty()) {
      report_error("--seed, --duration and --fidelity are for simulating, not for a --trace");
      return 2;
    }
    return render_trace(c.trace_path, job, c.quiet);
  }
  RunOptions run;
  if (!c.scenario.empty()) run.scenario = c.scenario;
  run.seed = c.seed;
  run.duration_s = c.duration_s;
  run.fidelity = c.fidelity;
  run.quiet = c.quiet;
  run.print_summary = false;
  run.video = job;
  run.stop_when_rendered = true;
  return run_scenario(run);
}

const CommandRegistration kRegistration(15, [](CLI::App& app) {
  auto c = std::make_shared<RenderCommand>();
  CLI::App* sub = app.add_subcommand(
      "render", "Render a run to MP4 (H.264) or one frame to PNG, from a scenario or a --trace");
  sub->add_option("scenario", c->scenario,
                  "Scenario to simulate and render (default: builtin:worlds/clv_lake.yaml)");
  sub->add_option("--trace", c->trace_path, "Play back a recorded trace instead of simulating");
  sub->add_option("-o,--output", c->job.output_path, "Output file: .mp4 (video) or .png (--at)")
      ->required();
  sub->add_option("--at", c->job.at_s, "Render the one frame at this simulated time (s) to PNG");
  sub->add_option("--fps", c->job.fps, "Video frames per second (default 30)");
  sub->add_option("--size", c->job.size, "Frame size WIDTHxHEIGHT (default 1280x720)");
  sub->add_option("--speedup", c->job.speedup, "Simulated seconds per video second (default 10)");
  sub->add_option("--from", c->job.from_s, "First simulated time to render (s)");
  sub->add_option("--to", c->job.to_s, "Last simulated time to render (s)");
  sub->add_option("--camera", c->job.camera, "top (default), chase:BOAT or free");
  sub->add_option("--quality", c->job.quality, "draft, normal (default) or high");
  sub->add_option("--backend", c->job.backend, "OpenGL context: osmesa (default) or egl");
  add_seed_option(*sub, c->seed, "Master seed (simulating only)");
  add_duration_option(*sub, c->duration_s, "Simulated seconds (simulating only)");
  sub->add_option("--fidelity", c->fidelity, "full or planar (simulating only)")
      ->check(CLI::IsMember({"full", "planar"}));
  sub->add_flag("-q,--quiet", c->quiet, "No progress bar");
  sub->callback([c] { set_exit_code(render_command(*c)); });
});

}  // namespace
}  // namespace flotilla::cli

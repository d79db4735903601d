// `flotilla render`: frames of a run as an MP4 (H.264) or, with --at, one PNG. From a scenario
// (simulated and rendered in one go) or from a recorded trace (--trace, played back without
// simulating). Ctrl-C finalises the video so far. Rendering options: docs/rendering.md.
#include "apps/flotilla/cli_options.h"
#include "apps/flotilla/command_registry.h"
#include "apps/flotilla/progress_bar.h"
#include "apps/flotilla/run_scenario.h"
#include "render/render_error.h"
#include "render/trace_playback.h"

namespace flotilla::cli {
namespace {

struct RenderCommand {
  std::string scenario;
  std::string trace_path;
  render::RenderJobText job;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string fidelity;
  bool quiet = false;
};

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
    TerminalJob terminal(!c.quiet, "rendering", " frames/s");
    return render::render_trace_file(c.trace_path, job, terminal.control());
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

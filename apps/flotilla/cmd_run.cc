// `flotilla run [SCENARIO]`: simulate a scenario headless (with its mission, if it has one),
// record it, print and export a summary. No argument runs the built-in default scenario
// (worlds/clv_lake.yaml, a CLV mission with interrupts). Ctrl-C stops the run cleanly: the trace,
// CSV and summary keep everything recorded so far, and a video (--video) is finalised.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "apps/flotilla/cli_options.h"
#include "apps/flotilla/command_registry.h"
#include "apps/flotilla/progress_bar.h"
#include "apps/flotilla/run_scenario.h"
#include "engine/core/diagnostics.h"
#include "engine/mission/mission_summary.h"
#include "engine/mission/scenario_run.h"
#include "engine/physics/water_world.h"
#include "engine/sim/csv_writer.h"
#include "engine/sim/run_summary.h"
#include "engine/sim/simulation.h"
#include "engine/sim/trace_writer.h"
#include "render/frame_output.h"
#include "render/live_frames.h"
#include "render/render_error.h"

namespace flotilla::cli {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int /*signal*/) {
  g_interrupted.store(true);
}

// Frames rendered during the run: the output file and the observer that renders into it.
struct LiveVideo {
  std::unique_ptr<render::FrameOutput> output;
  std::unique_ptr<render::LiveFrames> frames;
};

LiveVideo start_video(const render::RenderJob& job, const sim::Simulation& simulation,
                      double duration_s) {
  render::FrameSchedule schedule;
  if (job.at_s) {
    if (*job.at_s > duration_s) {
      throw render::RenderError("--at " + std::to_string(*job.at_s) +
                                " s is after the end of the run (" + std::to_string(duration_s) +
                                " s)");
    }
    schedule.from_s = schedule.to_s = *job.at_s;
  } else {
    schedule = render::make_schedule(job, 0.0, duration_s);
  }
  LiveVideo v;
  if (job.kind == render::OutputKind::kPng) {
    v.output = render::make_png_output(job.output_path);
  } else {
    render::VideoSettings settings = job.video;
    settings.comment = render::video_comment(schedule);
    v.output = render::make_video_output(job.output_path, settings);
  }
  v.frames = std::make_unique<render::LiveFrames>(simulation, job.render, schedule, v.output.get());
  return v;
}

}  // namespace

int run_scenario(const RunOptions& o) {
  mission::RunOverrides overrides;
  overrides.seed = o.seed;
  if (o.duration_s) {
    if (!(*o.duration_s > 0.0)) {
      report_error("--duration must be positive");
      return 2;
    }
    overrides.duration_s = o.duration_s;
  }
  if (!o.fidelity.empty()) {
    overrides.fidelity = o.fidelity == "full" ? world::Fidelity::kFull : world::Fidelity::kPlanar;
  }
  std::unique_ptr<mission::ScenarioRun> scenario_run;
  try {
    scenario_run = std::make_unique<mission::ScenarioRun>(o.scenario, overrides);
  } catch (const LoadError& e) {
    std::cerr << e.what() << "\n";
    report_error("cannot load scenario '" + o.scenario + "'");
    return 2;
  }
  for (const Diagnostic& w : scenario_run->scenario().scenario.warnings) {
    std::cerr << w.format() << "\n";
  }
  sim::Simulation& simulation = scenario_run->simulation();
  const world::ScenarioSpec& scenario = simulation.scenario();
  std::unique_ptr<sim::TraceWriter> trace;
  std::unique_ptr<sim::CsvWriter> csv;
  try {
    if (!o.trace_path.empty()) trace = std::make_unique<sim::TraceWriter>(o.trace_path, simulation);
    if (!o.csv_path.empty()) csv = std::make_unique<sim::CsvWriter>(o.csv_path, simulation);
  } catch (const std::exception& e) {
    report_error(e.what());
    return 2;
  }
  if (!o.summary_path.empty()) {
    std::ofstream probe(o.summary_path, std::ios::app);
    if (!probe) {
      report_error("cannot write summary file '" + o.summary_path + "'");
      return 2;
    }
  }
  sim::EventCounter counter;
  simulation.add_observer(&counter);
  if (trace) simulation.add_observer(trace.get());
  if (csv) simulation.add_observer(csv.get());
  LiveVideo video;
  if (o.video) {
    try {
      video = start_video(*o.video, simulation, scenario.sim.duration_s);
    } catch (const LoadError& e) {
      std::cerr << e.what() << "\n";
      report_error("cannot load the boat models to render");
      return 2;
    } catch (const render::RenderError& e) {
      report_error(e.what());
      return 2;
    }
    simulation.add_observer(video.frames.get());
  }

  g_interrupted.store(false);
  auto previous = std::signal(SIGINT, on_sigint);
  const bool show_progress = !o.quiet && isatty(STDERR_FILENO);
  ProgressBar bar(show_progress, video.frames ? "rendering" : "simulating",
                  video.frames ? " frames/s" : "x real time");
  const auto start = std::chrono::steady_clock::now();
  std::string reason = "duration";
  int code = 0;
  try {
    while (!scenario_run->finished()) {
      if (g_interrupted.load()) {
        reason = "interrupted";
        code = 130;
        break;
      }
      simulation.step();
      if (video.frames && o.stop_when_rendered && video.frames->done()) break;
      if ((simulation.tick() & 0xff) == 0) {
        if (video.frames) {
          bar.update(static_cast<double>(video.frames->frames_done()),
                     static_cast<double>(video.frames->frame_count()));
        } else {
          bar.update(simulation.time_s(), scenario.sim.duration_s);
        }
      }
    }
    if (code == 0) reason = scenario_run->end_reason();
  } catch (const physics::PhysicsError& e) {
    reason = std::string("error: ") + e.what();
    report_error(e.what());
    code = 3;
  } catch (const render::RenderError& e) {
    reason = std::string("error: ") + e.what();
    report_error(e.what());
    code = 2;
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bar.finish();
  std::signal(SIGINT, previous);

  try {
    if (trace) trace->finish(simulation, reason);
    if (csv) csv->finish(simulation);
  } catch (const std::exception& e) {
    report_error(e.what());
    if (code == 0) code = 2;
  }
  if (video.frames) {
    // Frames still due are rendered only after a normal end; an interrupted video is closed as it
    // is, and plays up to its last frame.
    try {
      if (code == 0) video.frames->finish(simulation, reason);
      video.output->finish();
    } catch (const std::exception& e) {
      report_error(e.what());
      if (code == 0) code = 2;
    }
    if (code == 130) {
      report_error("video '" + o.video->output_path + "' finalised with " +
                   std::to_string(video.output->frames()) + " frames");
    }
  }
  const sim::RunSummary summary = sim::summarize(simulation, wall_s, reason, counter.counts());
  std::optional<mission::MissionStats> mission_stats;
  if (const mission::MissionRun* m = scenario_run->mission()) mission_stats = m->stats();
  if (!o.summary_path.empty()) {
    std::ofstream out(o.summary_path, std::ios::trunc);
    const std::string json = sim::summary_json(summary);
    out << (mission_stats ? mission::add_mission_summary(json, *mission_stats) : json);
    if (!out) {
      report_error("writing summary file '" + o.summary_path + "' failed");
      if (code == 0) code = 2;
    }
  }
  if (!o.quiet && o.print_summary) {
    std::cout << sim::summary_text(summary);
    if (mission_stats) std::cout << mission::mission_summary_text(*mission_stats);
    std::cout << std::flush;
  }
  if (code == 130)
    report_error("interrupted at t=" + std::to_string(simulation.time_s()) + " s; outputs kept");
  return code;
}

namespace {

const CommandRegistration kRegistration(10, [](CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "Simulate a scenario headless (no SCENARIO: the built-in CLV mission on the lake)");
  sub->add_option("scenario", opts->scenario,
                  "Scenario file (YAML, docs/world-format.md, docs/mission-format.md); default: "
                  "builtin:worlds/clv_lake.yaml");
  add_seed_option(*sub, opts->seed, "Master seed (overrides the scenario's)");
  add_duration_option(*sub, opts->duration_s, "Simulated seconds (overrides the scenario's)");
  sub->add_option("--fidelity", opts->fidelity, "full (6-DOF, 240 Hz) or planar (x, y, yaw, 40 Hz)")
      ->check(CLI::IsMember({"full", "planar"}));
  sub->add_option("--trace", opts->trace_path,
                  "Write the trace (JSON Lines, docs/trace-format.md)");
  sub->add_option("--csv", opts->csv_path, "Write boat states as CSV, one row per boat per sample");
  sub->add_option("--summary", opts->summary_path, "Write the run summary as JSON");
  sub->add_flag("-q,--quiet", opts->quiet, "No progress bar and no summary on the terminal");
  auto video_path = std::make_shared<std::string>();
  sub->add_option("--video", *video_path,
                  "Also render the run to this MP4 (as `flotilla render SCENARIO -o FILE`)");
  sub->callback([opts, video_path] {
    RunOptions o = *opts;
    if (!video_path->empty()) {
      render::RenderJobText text;
      text.output_path = *video_path;
      try {
        o.video = render::make_render_job(text);
      } catch (const render::RenderError& e) {
        report_error(e.what());
        set_exit_code(2);
        return;
      }
    }
    set_exit_code(run_scenario(o));
  });
});

}  // namespace
}  // namespace flotilla::cli

// `flotilla run [SCENARIO]`: simulate a scenario headless (with its mission, if it has one),
// record it, print and export a summary. No argument runs the built-in default scenario
// (worlds/clv_lake.yaml, a CLV mission with interrupts). Ctrl-C stops the run cleanly: the trace,
// CSV and summary keep everything recorded so far.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "apps/flotilla/command_registry.h"
#include "apps/flotilla/progress_bar.h"
#include "engine/core/diagnostics.h"
#include "engine/mission/mission_summary.h"
#include "engine/mission/scenario_run.h"
#include "engine/physics/water_world.h"
#include "engine/sim/csv_writer.h"
#include "engine/sim/run_summary.h"
#include "engine/sim/simulation.h"
#include "engine/sim/trace_writer.h"

namespace flotilla::cli {
namespace {

constexpr const char* kDefaultScenario = "builtin:worlds/clv_lake.yaml";

std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int /*signal*/) {
  g_interrupted.store(true);
}

struct RunOptions {
  std::string scenario = kDefaultScenario;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  std::string fidelity;  // "", "full" or "planar"
  std::string trace_path, csv_path, summary_path;
  bool quiet = false;
};

int run(const RunOptions& o) {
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

  g_interrupted.store(false);
  auto previous = std::signal(SIGINT, on_sigint);
  const bool show_progress = !o.quiet && isatty(STDERR_FILENO);
  ProgressBar bar(show_progress, "simulating");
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
      if ((simulation.tick() & 0xff) == 0) {
        bar.update(simulation.time_s(), scenario.sim.duration_s);
      }
    }
    if (code == 0) reason = scenario_run->end_reason();
  } catch (const physics::PhysicsError& e) {
    reason = std::string("error: ") + e.what();
    report_error(e.what());
    code = 3;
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
  if (!o.quiet) {
    std::cout << sim::summary_text(summary);
    if (mission_stats) std::cout << mission::mission_summary_text(*mission_stats);
    std::cout << std::flush;
  }
  if (code == 130)
    report_error("interrupted at t=" + std::to_string(simulation.time_s()) + " s; outputs kept");
  return code;
}

const CommandRegistration kRegistration(10, [](CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "Simulate a scenario headless (no SCENARIO: the built-in CLV mission on the lake)");
  sub->add_option("scenario", opts->scenario,
                  "Scenario file (YAML, docs/world-format.md, docs/mission-format.md); default: "
                  "builtin:worlds/clv_lake.yaml");
  sub->add_option("--seed", opts->seed, "Master seed (overrides the scenario's)");
  sub->add_option("--duration", opts->duration_s, "Simulated seconds (overrides the scenario's)");
  sub->add_option("--fidelity", opts->fidelity, "full (6-DOF, 240 Hz) or planar (x, y, yaw, 40 Hz)")
      ->check(CLI::IsMember({"full", "planar"}));
  sub->add_option("--trace", opts->trace_path,
                  "Write the trace (JSON Lines, docs/trace-format.md)");
  sub->add_option("--csv", opts->csv_path, "Write boat states as CSV, one row per boat per sample");
  sub->add_option("--summary", opts->summary_path, "Write the run summary as JSON");
  sub->add_flag("-q,--quiet", opts->quiet, "No progress bar and no summary on the terminal");
  sub->callback([opts] { set_exit_code(run(*opts)); });
});

}  // namespace
}  // namespace flotilla::cli

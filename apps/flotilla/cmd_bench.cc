// `flotilla bench`: real-time factor and microseconds per boat-step of the full model (forces,
// controllers, batteries) next to a bare Bullet baseline of the same bodies, in one run, for
// 1..1000 boats in both fidelities. Cases and their timing: engine/perf (shared with sim_bench).
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "apps/flotilla/command_registry.h"
#include "engine/core/diagnostics.h"
#include "engine/perf/case_timing.h"

namespace flotilla::cli {
namespace {

struct BenchOptions {
  std::vector<int> boats{1, 10, 100, 1000};
  std::string fidelity = "both";
  double seconds = 60.0;
  long min_boat_steps = 200000;
  long max_boat_steps = 4000000;
  int rounds = 5;
  double full_hz = 1.0 / perf::kFullDt_s;
  double planar_hz = 1.0 / perf::kPlanarDt_s;
  bool no_shore = false;
  std::string clock = "wall";
  std::string csv;
  std::string model;
  double dt_for(world::Fidelity f) const {
    return 1.0 / (f == world::Fidelity::kFull ? full_hz : planar_hz);
  }
  perf::CaseSettings case_settings() const {
    return {seconds, min_boat_steps, max_boat_steps, rounds, !no_shore, clock == "cpu"};
  }
};

void print_header(const std::string& model_name, const BenchOptions& o) {
  std::printf("flotilla bench: model '%s', best of %d rounds per case (full and bare alternate)\n",
              model_name.c_str(), o.rounds);
  std::printf("full = forces + controllers + batteries; bare = same Bullet bodies, no forces%s\n",
              o.no_shore ? "; no shore walls" : "");
  std::printf("RTF = real-time factor; us/bs = microseconds per boat-step; steps = per round;\n");
  std::printf("clock: %s time; cpu%% = CPU time / wall time of the best full-model round\n\n",
              o.clock == "cpu" ? "process CPU" : "wall (steady_clock)");
  std::printf("%-8s %-7s %5s %6s | %10s %10s %5s | %10s %10s | %9s %5s\n", "fidelity", "dt_s",
              "boats", "steps", "full RTF", "full us/bs", "m/s", "bare RTF", "bare us/bs",
              "full/bare", "cpu%");
}

void print_row(const perf::CaseResult& r) {
  char dt[32];
  std::snprintf(dt, sizeof dt, "1/%.0f", 1.0 / r.dt_s);
  std::printf("%-8s %-7s %5d %6ld | %9.1fx %10.3f %5.2f | %9.1fx %10.3f | %8.2fx %4.0f%%\n",
              perf::fidelity_name(r.fidelity), dt, r.boats, r.steps, r.rtf(r.full),
              r.us_per_boat_step(r.full), r.full_speed_mps, r.rtf(r.bare),
              r.us_per_boat_step(r.bare), r.ratio(), 100.0 * r.cpu_share());
  std::fflush(stdout);
}

void print_targets(const std::vector<perf::CaseResult>& results) {
  std::printf("\ntargets (issue 2):\n");
  const perf::CaseResult* worst = nullptr;
  for (const perf::CaseResult& r : results)
    if (!worst || r.ratio() > worst->ratio()) worst = &r;
  if (worst) {
    std::printf("  full/bare per boat-step <= 2x: worst %.2fx (%s, %d boats) -> %s\n",
                worst->ratio(), perf::fidelity_name(worst->fidelity), worst->boats,
                worst->ratio() <= 2.0 ? "met" : "MISSED");
  }
  for (const perf::CaseResult& r : results) {
    if (r.fidelity == world::Fidelity::kFull && r.boats == 10 && r.dt_s == perf::kFullDt_s) {
      std::printf("  10 boats full fidelity >= 300x real time: %.1fx -> %s\n", r.rtf(r.full),
                  r.rtf(r.full) >= 300.0 ? "met" : "MISSED");
    }
    if (r.fidelity == world::Fidelity::kPlanar && r.boats == 1000) {
      std::printf("  1000 boats planar (dt 1/%.0f s) >= 50x real time: %.1fx -> %s\n", 1.0 / r.dt_s,
                  r.rtf(r.full), r.rtf(r.full) >= 50.0 ? "met" : "MISSED");
    }
  }
}

void run_bench(const BenchOptions& o) {
  std::shared_ptr<const model::BoatModel> model;
  std::string model_name = "built-in default";
  try {
    if (o.model.empty()) {
      model = perf::bench_model(model::default_boat_model());
    } else {
      ensure_embedded_data();
      model = perf::bench_model(model::load_boat_model(o.model));
      model_name = o.model;
    }
  } catch (const LoadError& e) {
    report_error(e.what());
    set_exit_code(1);
    return;
  }
  std::vector<world::Fidelity> fids;
  if (o.fidelity != "planar") fids.push_back(world::Fidelity::kFull);
  if (o.fidelity != "full") fids.push_back(world::Fidelity::kPlanar);

  print_header(model_name, o);
  std::vector<perf::CaseResult> results;
  try {
    for (world::Fidelity f : fids) {
      for (int n : o.boats) {
        results.push_back(perf::run_case(o.case_settings(), model, f, o.dt_for(f), n));
        print_row(results.back());
      }
    }
  } catch (const physics::PhysicsError& e) {
    report_error(e.what());
    set_exit_code(1);
    return;
  }
  print_targets(results);
  if (!o.csv.empty() && !perf::write_results_csv(o.csv, results)) {
    report_error("cannot write --csv file '" + o.csv + "'");
    set_exit_code(1);
  }
}

CommandRegistration reg(90, [](CLI::App& app) {
  auto opts = std::make_shared<BenchOptions>();
  auto* sub = app.add_subcommand(
      "bench", "Real-time factor and us per boat-step of the full model vs a bare Bullet baseline");
  sub->add_option("--boats", opts->boats, "Boat counts, comma-separated")
      ->delimiter(',')
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--fidelity", opts->fidelity, "full (dt 1/240 s), planar (dt 1/40 s) or both")
      ->check(CLI::IsMember({"full", "planar", "both"}))
      ->capture_default_str();
  sub->add_option("--seconds", opts->seconds,
                  "Simulated seconds per case (all rounds), within --min/--max-boat-steps")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--min-boat-steps", opts->min_boat_steps,
                  "Fewest boats x steps per case (small cases run longer than --seconds)")
      ->check(CLI::Range(1L, std::numeric_limits<long>::max()))
      ->capture_default_str();
  sub->add_option("--max-boat-steps", opts->max_boat_steps,
                  "Cap on boats x steps per case (keeps 1000 full-fidelity boats affordable)")
      ->check(CLI::Range(1L, std::numeric_limits<long>::max()))
      ->capture_default_str();
  sub->add_option("--rounds", opts->rounds, "Timed rounds per case (full and bare alternate)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  sub->add_option("--full-hz", opts->full_hz, "Physics rate of the full fidelity")
      ->check(CLI::Range(1.0, 10000.0))
      ->capture_default_str();
  sub->add_option("--planar-hz", opts->planar_hz, "Physics rate of the planar fidelity")
      ->check(CLI::Range(1.0, 10000.0))
      ->capture_default_str();
  sub->add_option("--clock", opts->clock,
                  "wall (steady_clock) or cpu (process CPU time, for a machine shared with others)")
      ->check(CLI::IsMember({"wall", "cpu"}))
      ->capture_default_str();
  sub->add_flag("--no-shore", opts->no_shore,
                "Leave out the shore walls (to see what they cost; real scenarios have them)");
  sub->add_option("--csv", opts->csv, "Also write the results as CSV rows to FILE");
  sub->add_option("--model", opts->model, "Boat model URDF (default: the built-in default model)");
  sub->callback([opts] { run_bench(*opts); });
});

}  // namespace
}  // namespace flotilla::cli

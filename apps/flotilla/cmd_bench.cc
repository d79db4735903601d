// `flotilla bench`: real-time factor and microseconds per boat-step of the full model (forces,
// controllers, batteries) next to a bare Bullet baseline of the same bodies, in one run, for
// 1..1000 boats in both fidelities. Cases: engine/perf/sim_cases.h (shared with sim_bench).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "apps/flotilla/command_registry.h"
#include "engine/core/diagnostics.h"
#include "engine/perf/sim_cases.h"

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
};

struct Timing {
  double wall_s = 0.0;  // best round
  double median_wall_s = 0.0;
  double cpu_s = 0.0;  // best round by CPU time
  double median_cpu_s = 0.0;
};

struct CaseResult {
  world::Fidelity fidelity = world::Fidelity::kFull;
  double dt_s = 0.0;
  int boats = 0;
  long steps = 0;  // timed steps per round
  int rounds = 0;
  Timing full, bare;
  double full_speed_mps = 0.0;  // mean boat speed at the end (the full model's boats do move)
  bool cpu_clock = false;       // report CPU time instead of wall time
  double secs(const Timing& t) const { return cpu_clock ? t.cpu_s : t.wall_s; }
  double rtf(const Timing& t) const { return steps * dt_s / secs(t); }
  double us_per_boat_step(const Timing& t) const { return secs(t) * 1e6 / (steps * boats); }
  double ratio() const { return secs(full) / secs(bare); }
  double cpu_share() const { return full.cpu_s / full.wall_s; }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Steps per round: the requested simulated seconds (all rounds together), raised to at least
// min_boat_steps boat-steps (few boats: enough work to time) and capped at max_boat_steps (1000
// full-fidelity boats stay affordable); at least 10 steps per round.
long steps_per_round(const BenchOptions& o, world::Fidelity f, int boats) {
  const double dt = o.dt_for(f);
  long total = static_cast<long>(std::llround(o.seconds / dt));
  total = std::max(total, o.min_boat_steps / boats);
  total = std::min(total, o.max_boat_steps / boats);
  return std::max(10L, total / o.rounds);
}

CaseResult run_case(const BenchOptions& o, const std::shared_ptr<const model::BoatModel>& model,
                    world::Fidelity f, int boats) {
  CaseResult r;
  r.fidelity = f;
  r.dt_s = o.dt_for(f);
  r.boats = boats;
  r.rounds = o.rounds;
  r.steps = steps_per_round(o, f, boats);
  const long warm = std::max(1L, r.steps * o.rounds / 4);
  const double travel_m =
      model->control.cruise_speed_mps * static_cast<double>(warm + r.steps * o.rounds) * r.dt_s;
  const perf::CaseSpec spec{boats, f, r.dt_s, 1.5 * travel_m + 50.0, !o.no_shore};

  auto full = perf::make_full(model, spec);
  auto bare = perf::make_bare(model, spec);
  for (long i = 0; i < warm; ++i) full->step();
  for (long i = 0; i < warm; ++i) bare->step();
  // Rounds alternate full and bare so both see the same machine load; the best round counts.
  std::vector<double> wf, wb, cf, cb;
  for (int k = 0; k < o.rounds; ++k) {
    const perf::StepTiming f_t = perf::time_steps(r.steps, [&] { full->step(); });
    const perf::StepTiming b_t = perf::time_steps(r.steps, [&] { bare->step(); });
    wf.push_back(f_t.wall_s);
    cf.push_back(f_t.cpu_s);
    wb.push_back(b_t.wall_s);
    cb.push_back(b_t.cpu_s);
  }
  r.cpu_clock = o.clock == "cpu";
  r.full = Timing{*std::min_element(wf.begin(), wf.end()), median(wf),
                  *std::min_element(cf.begin(), cf.end()), median(cf)};
  r.bare = Timing{*std::min_element(wb.begin(), wb.end()), median(wb),
                  *std::min_element(cb.begin(), cb.end()), median(cb)};
  r.full_speed_mps = perf::mean_speed_mps(*full);
  return r;
}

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

void print_row(const CaseResult& r) {
  char dt[32];
  std::snprintf(dt, sizeof dt, "1/%.0f", 1.0 / r.dt_s);
  std::printf("%-8s %-7s %5d %6ld | %9.1fx %10.3f %5.2f | %9.1fx %10.3f | %8.2fx %4.0f%%\n",
              perf::fidelity_name(r.fidelity), dt, r.boats, r.steps, r.rtf(r.full),
              r.us_per_boat_step(r.full), r.full_speed_mps, r.rtf(r.bare),
              r.us_per_boat_step(r.bare), r.ratio(), 100.0 * r.cpu_share());
  std::fflush(stdout);
}

void print_targets(const std::vector<CaseResult>& results) {
  std::printf("\ntargets (issue 2):\n");
  const CaseResult* worst = nullptr;
  for (const CaseResult& r : results)
    if (!worst || r.ratio() > worst->ratio()) worst = &r;
  if (worst) {
    std::printf("  full/bare per boat-step <= 2x: worst %.2fx (%s, %d boats) -> %s\n",
                worst->ratio(), perf::fidelity_name(worst->fidelity), worst->boats,
                worst->ratio() <= 2.0 ? "met" : "MISSED");
  }
  for (const CaseResult& r : results) {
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

bool write_csv(const std::string& path, const std::vector<CaseResult>& results) {
  std::ofstream out(path);
  if (!out) return false;
  out << "fidelity,dt_s,boats,steps_per_round,rounds,clock,full_wall_s,full_median_wall_s,"
         "full_cpu_s,full_median_cpu_s,full_rtf,full_us_per_boat_step,full_mean_speed_mps,"
         "bare_wall_s,bare_median_wall_s,bare_cpu_s,bare_median_cpu_s,bare_rtf,"
         "bare_us_per_boat_step,full_over_bare\n";
  out.precision(6);
  for (const CaseResult& r : results) {
    out << perf::fidelity_name(r.fidelity) << ',' << r.dt_s << ',' << r.boats << ',' << r.steps
        << ',' << r.rounds << ',' << (r.cpu_clock ? "cpu" : "wall");
    for (const Timing* t : {&r.full, &r.bare}) {
      out << ',' << t->wall_s << ',' << t->median_wall_s << ',' << t->cpu_s << ','
          << t->median_cpu_s << ',' << r.rtf(*t) << ',' << r.us_per_boat_step(*t);
      if (t == &r.full) out << ',' << r.full_speed_mps;
    }
    out << ',' << r.ratio() << '\n';
  }
  return static_cast<bool>(out);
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
  std::vector<CaseResult> results;
  try {
    for (world::Fidelity f : fids) {
      for (int n : o.boats) {
        results.push_back(run_case(o, model, f, n));
        print_row(results.back());
      }
    }
  } catch (const physics::PhysicsError& e) {
    report_error(e.what());
    set_exit_code(1);
    return;
  }
  print_targets(results);
  if (!o.csv.empty() && !write_csv(o.csv, results)) {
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

// Timing the benchmark cases: warm-up, alternating rounds, best and median.
#include "engine/perf/case_timing.h"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace flotilla::perf {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Timing best_and_median(const std::vector<double>& wall, const std::vector<double>& cpu) {
  return Timing{*std::min_element(wall.begin(), wall.end()), median(wall),
                *std::min_element(cpu.begin(), cpu.end()), median(cpu)};
}

}  // namespace

long steps_per_round(const CaseSettings& s, double dt_s, int boats) {
  long total = static_cast<long>(std::llround(s.seconds / dt_s));
  total = std::max(total, s.min_boat_steps / boats);
  total = std::min(total, s.max_boat_steps / boats);
  return std::max(10L, total / s.rounds);
}

CaseResult run_case(const CaseSettings& s, const std::shared_ptr<const model::BoatModel>& model,
                    world::Fidelity f, double dt_s, int boats) {
  CaseResult r;
  r.fidelity = f;
  r.dt_s = dt_s;
  r.boats = boats;
  r.rounds = s.rounds;
  r.steps = steps_per_round(s, dt_s, boats);
  r.cpu_clock = s.cpu_clock;
  const long warm = std::max(1L, r.steps * s.rounds / 4);
  const double travel_m =
      model->control.cruise_speed_mps * static_cast<double>(warm + r.steps * s.rounds) * r.dt_s;
  const CaseSpec spec{boats, f, r.dt_s, 1.5 * travel_m + 50.0, s.shore};

  auto full = make_full(model, spec);
  auto bare = make_bare(model, spec);
  for (long i = 0; i < warm; ++i) full->step();
  for (long i = 0; i < warm; ++i) bare->step();
  // Rounds alternate full and bare so both see the same machine load; the best round counts.
  std::vector<double> wf, wb, cf, cb;
  for (int k = 0; k < s.rounds; ++k) {
    const StepTiming f_t = time_steps(r.steps, [&] { full->step(); });
    const StepTiming b_t = time_steps(r.steps, [&] { bare->step(); });
    wf.push_back(f_t.wall_s);
    cf.push_back(f_t.cpu_s);
    wb.push_back(b_t.wall_s);
    cb.push_back(b_t.cpu_s);
  }
  r.full = best_and_median(wf, cf);
  r.bare = best_and_median(wb, cb);
  r.full_speed_mps = mean_speed_mps(*full);
  return r;
}

bool write_results_csv(const std::string& path, const std::vector<CaseResult>& results) {
  std::ofstream out(path);
  if (!out) return false;
  out << "fidelity,dt_s,boats,steps_per_round,rounds,clock,full_wall_s,full_median_wall_s,"
         "full_cpu_s,full_median_cpu_s,full_rtf,full_us_per_boat_step,full_mean_speed_mps,"
         "bare_wall_s,bare_median_wall_s,bare_cpu_s,bare_median_cpu_s,bare_rtf,"
         "bare_us_per_boat_step,full_over_bare\n";
  out.precision(6);
  for (const CaseResult& r : results) {
    out << fidelity_name(r.fidelity) << ',' << r.dt_s << ',' << r.boats << ',' << r.steps << ','
        << r.rounds << ',' << (r.cpu_clock ? "cpu" : "wall");
    for (const Timing* t : {&r.full, &r.bare}) {
      out << ',' << t->wall_s << ',' << t->median_wall_s << ',' << t->cpu_s << ','
          << t->median_cpu_s << ',' << r.rtf(*t) << ',' << r.us_per_boat_step(*t);
      if (t == &r.full) out << ',' << r.full_speed_mps;
    }
    out << ',' << r.ratio() << '\n';
  }
  return static_cast<bool>(out);
}

}  // namespace flotilla::perf

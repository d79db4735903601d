// The benchmark cases shared by `flotilla bench` and bench/sim/sim_bench: N boats on a 6 m grid in
// a large open lake, each following a long straight path (full model), or the same bodies stepped
// by bare Bullet with no forces (baseline). Library flotilla::perf, so the product includes no
// bench/ header.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/boat_model.h"
#include "engine/physics/water_world.h"
#include "engine/sim/simulation.h"
#include "engine/world/world_spec.h"

namespace flotilla::perf {

inline constexpr double kGridSpacing_m = 6.0;
inline constexpr double kFullDt_s = 1.0 / 240.0;
inline constexpr double kPlanarDt_s = 1.0 / 40.0;

double default_dt_for(world::Fidelity f);

const char* fidelity_name(world::Fidelity f);

// Start position of boat i of n: a square grid, kGridSpacing_m apart, rows along +y.
Vec2 grid_position(int i, int n);

// The model as benchmarked: unchanged except for a battery that cannot run flat during a
// benchmark (an empty battery would cut the thrust and change the work per step). The battery
// model itself still runs at every control tick.
std::shared_ptr<const model::BoatModel> bench_model(model::BoatModel m);

// One benchmark case.
struct CaseSpec {
  int boats = 1;
  world::Fidelity fidelity = world::Fidelity::kFull;
  double dt_s = kFullDt_s;
  double path_length_m = 1000.0;  // straight-line travel each boat is given
  bool shore = true;              // false: no shore walls at all (for the analysis)
};

CaseSpec make_case(int boats, world::Fidelity f, double path_length_m);

// A scenario with `c.boats` boats heading +x, in a square lake (shore walls included, as in every
// real scenario) large enough for `c.path_length_m` of travel without touching anything.
world::ScenarioSpec make_scenario(const CaseSpec& c);

// The full model: forces, controllers and batteries; every boat follows a straight path.
std::unique_ptr<sim::Simulation> make_full(std::shared_ptr<const model::BoatModel> model,
                                           const CaseSpec& c);

// The baseline: the same bodies in the same world, no forces (not even gravity), each moving at
// the model's cruise speed so the broadphase has work to do.
struct BareWorld {
  world::ScenarioSpec scenario;
  fields::CurrentField current;
  std::unique_ptr<physics::WaterWorld> world;
  double time_s = 0.0;

  void step() {
    world->step(time_s);
    time_s += world->options().dt_s;
  }
};

std::unique_ptr<BareWorld> make_bare(std::shared_ptr<const model::BoatModel> model,
                                     const CaseSpec& c);

// Mean horizontal ground speed of the boats now (a check that the full model's boats move).
double mean_speed_mps(const sim::Simulation& sim);

struct StepTiming {
  double wall_s = 0.0;  // steady_clock
  double cpu_s = 0.0;   // process CPU time (std::clock): excludes time other processes took
};

// Wall-clock and CPU seconds to call `step` `steps` times (clocks are fine here: the benchmark is
// not the simulation).
template <typename Step>
StepTiming time_steps(long steps, Step&& step) {
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) step();
  const auto t1 = std::chrono::steady_clock::now();
  const std::clock_t c1 = std::clock();
  return {std::chrono::duration<double>(t1 - t0).count(),
          static_cast<double>(c1 - c0) / CLOCKS_PER_SEC};
}

}  // namespace flotilla::perf

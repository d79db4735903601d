// The benchmark cases shared by `flotilla bench` and sim_bench: N boats on a 6 m grid in a large
// open lake, each following a long straight path (full model), or the same bodies stepped by bare
// Bullet with no forces (baseline). Header-only so the CLI can use it without another library.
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

namespace flotilla::bench {

inline constexpr double kGridSpacing_m = 6.0;
inline constexpr double kFullDt_s = 1.0 / 240.0;
inline constexpr double kPlanarDt_s = 1.0 / 40.0;

inline double default_dt_for(world::Fidelity f) {
  return f == world::Fidelity::kFull ? kFullDt_s : kPlanarDt_s;
}

inline const char* fidelity_name(world::Fidelity f) {
  return f == world::Fidelity::kFull ? "full" : "planar";
}

// Start position of boat i of n: a square grid, kGridSpacing_m apart, rows along +y.
inline Vec2 grid_position(int i, int n) {
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  return {kGridSpacing_m * (i / cols), kGridSpacing_m * (i % cols)};
}

// The model as benchmarked: unchanged except for a battery that cannot run flat during a
// benchmark (an empty battery would cut the thrust and change the work per step). The battery
// model itself still runs at every control tick.
inline std::shared_ptr<const model::BoatModel> bench_model(model::BoatModel m) {
  m.battery.capacity = std::max(m.battery.capacity, 1e12);
  return std::make_shared<const model::BoatModel>(std::move(m));
}

// One benchmark case.
struct CaseSpec {
  int boats = 1;
  world::Fidelity fidelity = world::Fidelity::kFull;
  double dt_s = kFullDt_s;
  double path_length_m = 1000.0;  // straight-line travel each boat is given
  bool shore = true;              // false: no shore walls at all (for the analysis)
};

inline CaseSpec make_case(int boats, world::Fidelity f, double path_length_m) {
  return CaseSpec{boats, f, default_dt_for(f), path_length_m, true};
}

// A scenario with `c.boats` boats heading +x, in a square lake (shore walls included, as in every
// real scenario) large enough for `c.path_length_m` of travel without touching anything.
inline world::ScenarioSpec make_scenario(const CaseSpec& c) {
  const int boats = c.boats;
  world::ScenarioSpec s;
  s.name = "bench";
  s.world.name = "bench_lake";
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(boats))));
  const double extent = kGridSpacing_m * cols;
  const double lo = -50.0, hi = extent + c.path_length_m + 100.0;
  if (c.shore) s.world.water.points = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
  s.sim.fidelity = c.fidelity;
  s.sim.dt_s = c.dt_s;
  s.sim.duration_s = 1e9;  // the benchmark decides how long to step
  s.sim.seed = 1;
  for (int i = 0; i < boats; ++i) {
    world::BoatSpec b;
    b.name = "boat" + std::to_string(i);
    b.position_m = grid_position(i, boats);
    s.boats.push_back(b);
  }
  return s;
}

// The full model: forces, controllers and batteries; every boat follows a straight path.
inline std::unique_ptr<sim::Simulation> make_full(std::shared_ptr<const model::BoatModel> model,
                                                  const CaseSpec& c) {
  const int boats = c.boats;
  world::ScenarioSpec s = make_scenario(c);
  std::vector<std::shared_ptr<const model::BoatModel>> models(static_cast<std::size_t>(boats),
                                                              model);
  auto sim = std::make_unique<sim::Simulation>(std::move(s), std::move(models));
  for (int i = 0; i < boats; ++i) {
    const Vec2 p = grid_position(i, boats);
    sim->follow_path(i, {p + Vec2(c.path_length_m, 0.0)});
  }
  return sim;
}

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

inline std::unique_ptr<BareWorld> make_bare(std::shared_ptr<const model::BoatModel> model,
                                            const CaseSpec& c) {
  auto bw = std::make_unique<BareWorld>();
  bw->scenario = make_scenario(c);
  bw->current = fields::CurrentField(bw->scenario.world.current);
  physics::WaterWorldOptions o;
  o.fidelity = c.fidelity;
  o.dt_s = c.dt_s;
  o.apply_forces = false;
  bw->world = std::make_unique<physics::WaterWorld>(bw->scenario.world, o, &bw->current, nullptr);
  for (const world::BoatSpec& b : bw->scenario.boats) {
    physics::BoatPlacement p;
    p.position_m = b.position_m;
    p.yaw_rad = b.yaw_rad;
    p.velocity_body_mps = Eigen::Vector3d(model->control.cruise_speed_mps, 0.0, 0.0);
    bw->world->add_boat(model, b.name, p);
  }
  return bw;
}

// Mean horizontal ground speed of the boats now (a check that the full model's boats move).
inline double mean_speed_mps(const sim::Simulation& sim) {
  double sum = 0.0;
  for (int i = 0; i < sim.boat_count(); ++i) sum += sim.kinematics(i).ground_speed_mps();
  return sim.boat_count() > 0 ? sum / sim.boat_count() : 0.0;
}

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

}  // namespace flotilla::bench

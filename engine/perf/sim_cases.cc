// The benchmark cases of `flotilla bench` and sim_bench: scenarios, the full and bare worlds.
#include "engine/perf/sim_cases.h"

namespace flotilla::perf {

double default_dt_for(world::Fidelity f) {
  return f == world::Fidelity::kFull ? kFullDt_s : kPlanarDt_s;
}

const char* fidelity_name(world::Fidelity f) {
  return f == world::Fidelity::kFull ? "full" : "planar";
}

Vec2 grid_position(int i, int n) {
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  return {kGridSpacing_m * (i / cols), kGridSpacing_m * (i % cols)};
}

std::shared_ptr<const model::BoatModel> bench_model(model::BoatModel m) {
  m.battery.capacity = std::max(m.battery.capacity, 1e12);
  return std::make_shared<const model::BoatModel>(std::move(m));
}

CaseSpec make_case(int boats, world::Fidelity f, double path_length_m) {
  return CaseSpec{boats, f, default_dt_for(f), path_length_m, true};
}

world::ScenarioSpec make_scenario(const CaseSpec& c) {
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

std::unique_ptr<sim::Simulation> make_full(std::shared_ptr<const model::BoatModel> model,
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

std::unique_ptr<BareWorld> make_bare(std::shared_ptr<const model::BoatModel> model,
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

double mean_speed_mps(const sim::Simulation& sim) {
  double sum = 0.0;
  for (int i = 0; i < sim.boat_count(); ++i) sum += sim.kinematics(i).ground_speed_mps();
  return sim.boat_count() > 0 ? sum / sim.boat_count() : 0.0;
}

}  // namespace flotilla::perf

// Scenario builders for loop tests: open water, default boats, no files needed (temporary
// folders: tests/support/temp_dir.h).
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "engine/model/boat_model.h"
#include "engine/sim/simulation.h"
#include "engine/world/world_spec.h"
#include "tests/support/temp_dir.h"

namespace flotilla::sim::testing {

inline world::ScenarioSpec open_scenario(int boats, world::Fidelity fidelity,
                                         double size_m = 3000.0) {
  world::ScenarioSpec s;
  s.name = "test";
  const double h = 0.5 * size_m;
  s.world.name = "open";
  s.world.water.points = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  s.sim.fidelity = fidelity;
  s.sim.dt_s = fidelity == world::Fidelity::kFull ? 1.0 / 240.0 : 1.0 / 40.0;
  s.sim.control_rate_hz = 20.0;
  s.sim.record_rate_hz = 10.0;
  for (int i = 0; i < boats; ++i) {
    world::BoatSpec b;
    b.name = "boat" + std::to_string(i);
    b.position_m = {0.0, 10.0 * i};
    s.boats.push_back(b);
  }
  return s;
}

inline std::vector<std::shared_ptr<const model::BoatModel>> default_models(
    const world::ScenarioSpec& s, const model::BoatModel& m = model::default_boat_model()) {
  auto shared = std::make_shared<const model::BoatModel>(m);
  return std::vector<std::shared_ptr<const model::BoatModel>>(s.boats.size(), shared);
}

inline void run_for(Simulation& sim, double seconds) {
  const auto ticks = static_cast<Tick>(std::llround(seconds / sim.dt_s()));
  for (Tick i = 0; i < ticks; ++i) sim.step();
}

}  // namespace flotilla::sim::testing

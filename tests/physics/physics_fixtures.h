// Shared helpers for physics tests: open-water worlds and a stepping loop.
#pragma once

#include <functional>

#include "engine/fields/current_field.h"
#include "engine/fields/wind_field.h"
#include "engine/model/boat_model.h"
#include "engine/physics/water_world.h"
#include "engine/world/world_spec.h"

namespace flotilla::physics::testing {

// A square lake of side `size_m` centred on the origin, no islands.
inline world::WorldSpec open_water(double size_m = 2000.0) {
  world::WorldSpec w;
  w.name = "open";
  const double h = 0.5 * size_m;
  w.water.points = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  return w;
}

// Owns the fields and the physical world for one test run.
struct Rig {
  world::WorldSpec spec;
  fields::CurrentField current;
  fields::WindField wind;
  std::unique_ptr<WaterWorld> world;
  double t_s = 0.0;

  Rig(world::WorldSpec s, world::Fidelity fidelity, double dt_s,
      world::CurrentSpec current_spec = {}, world::WindSpec wind_spec = {})
      : spec(std::move(s)),
        current(std::move(current_spec)),
        wind(std::move(wind_spec), RngStream(1, "wind")) {
    WaterWorldOptions o;
    o.fidelity = fidelity;
    o.dt_s = dt_s;
    world = std::make_unique<WaterWorld>(spec, o, &current, &wind);
  }

  int add(const model::BoatModel& m, const BoatPlacement& p, const std::string& name = "boat") {
    return world->add_boat(std::make_shared<const model::BoatModel>(m), name, p);
  }

  // Steps for `duration_s`, calling `each` (if given) after every step.
  void run(double duration_s, const std::function<void()>& each = {}) {
    const double dt = world->options().dt_s;
    const long steps = std::lround(duration_s / dt);
    for (long i = 0; i < steps; ++i) {
      wind.advance(dt);
      world->step(t_s);
      t_s += dt;
      if (each) each();
    }
  }
};

inline double dt_for(world::Fidelity f) {
  return f == world::Fidelity::kFull ? 1.0 / 240.0 : 1.0 / 40.0;
}

}  // namespace flotilla::physics::testing

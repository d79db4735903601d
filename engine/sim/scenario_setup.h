// From files to a ready Simulation: loads each distinct boat model of a scenario once and hands
// one shared model per boat to the loop.
#pragma once

#include <memory>
#include <vector>

#include "engine/model/boat_model.h"
#include "engine/world/world_spec.h"

namespace flotilla::sim {

// One model per boat of `scenario`, in order; boats naming the same file share one model.
// Throws flotilla::LoadError with every model's diagnostics.
std::vector<std::shared_ptr<const model::BoatModel>> load_boat_models(
    const world::ScenarioSpec& scenario);

// The default step for a fidelity (full 240 Hz, planar 40 Hz), as the scenario loader uses.
double default_dt_s(world::Fidelity fidelity);

}  // namespace flotilla::sim

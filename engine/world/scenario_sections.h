// Readers of a scenario's `boats:`, `sim:` and `commands:` sections (internal to the loader).
#pragma once

#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/world/layered_yaml.h"
#include "engine/world/world_spec.h"

namespace flotilla::world {

// Boats with their model paths resolved (and checked to exist), start poses on water.
std::vector<BoatSpec> read_boats(const LayeredValue& value, const WorldSpec& world,
                                 DiagnosticSink& sink);

// Simulation settings; `value` may be undefined (all defaults).
SimSettings read_sim(const LayeredValue& value, DiagnosticSink& sink);

// Scripted commands, sorted by time (stable). Points may be [x, y] or names of the world's points.
std::vector<CommandSpec> read_commands(const LayeredValue& value, const WorldSpec& world,
                                       const std::vector<BoatSpec>& boats, const SimSettings& sim,
                                       DiagnosticSink& sink);

}  // namespace flotilla::world

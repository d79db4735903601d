// Geometric checks of a loaded world: islands inside the water, named points on the water, and
// the land test shared with the boat and command checks.
#pragma once

#include <optional>
#include <string>

#include "engine/core/diagnostics.h"
#include "engine/core/geometry.h"
#include "engine/world/world_loader.h"
#include "engine/world/world_spec.h"

namespace flotilla::world {

// Why p is not on open water ("outside the water area", "inside island 'rock'"), or nullopt.
// An empty water polygon (one that failed to load) counts as water everywhere.
std::optional<std::string> land_reason(const WorldSpec& world, const Vec2& p);

// Distance (m) from p to the nearest shore, island or obstacle boundary.
double distance_to_land(const WorldSpec& world, const Vec2& p);

// Reports islands outside the water, points on land, and warns about obstacles outside the water
// and current grids that do not cover the water.
void validate_world(const WorldSpec& world, const WorldSources& sources, DiagnosticSink& sink);

}  // namespace flotilla::world

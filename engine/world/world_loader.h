// Reads the `world:` section of a scenario into a WorldSpec, keeping the source locations of the
// polygons' points for the geometric checks of world_validator.h.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/world/layered_yaml.h"
#include "engine/world/name_registry.h"
#include "engine/world/read_helpers.h"
#include "engine/world/world_spec.h"

namespace flotilla::world {

// Where the world's polygons were written; parallel to WorldSpec's islands and obstacles. A polygon
// with a shape error is left out of both (the error is already reported).
struct WorldSources {
  std::optional<PolygonSource> water;
  std::vector<PolygonSource> islands;
  std::vector<PolygonSource> obstacles;
  SourceLocation current_where;
};

// `default_name` is used when the world has no `name:`.
WorldSpec read_world(const LayeredValue& value, const std::string& default_name,
                     DiagnosticSink& sink, WorldSources* sources);

}  // namespace flotilla::world

// Reads the `current:` and `wind:` sections of a world (see docs/world-format.md).
#pragma once

#include "engine/core/diagnostics.h"
#include "engine/world/layered_yaml.h"
#include "engine/world/world_spec.h"

namespace flotilla::world {

// `value` may be undefined (no current: still water). A gridded field's CSV is read relative to the
// file that names it.
CurrentSpec read_current(const LayeredValue& value, DiagnosticSink& sink);
WindSpec read_wind(const LayeredValue& value, DiagnosticSink& sink);

}  // namespace flotilla::world

// Reads a boat model's YAML parameter sidecar (hull, hydrodynamics, actuators, wind drag, battery,
// control) into a BoatModel; format and defaults in docs/boat-model-format.md.
#pragma once

#include <string>

#include "engine/core/diagnostics.h"
#include "engine/model/boat_model.h"

namespace flotilla::model {

// Parses `text` (the sidecar's contents, `path` for messages) and overwrites the parameters it
// sets; keys left out keep the values already in `model`. Every problem goes to `sink`. A YAML
// syntax error is reported into the sink too.
void read_sidecar(const std::string& text, const std::string& path, BoatModel& model,
                  DiagnosticSink& sink);

}  // namespace flotilla::model

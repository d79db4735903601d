// Reads the URDF part of a boat model with urdfdom: the link's inertial, visual and collision
// geometry (meshes through mesh_loader), and the <flotilla sidecar="..."/> extension element.
// tinyxml (urdfdom's own XML parser) supplies line and column numbers for messages.
#pragma once

#include <optional>
#include <string>

#include "engine/core/diagnostics.h"
#include "engine/model/boat_model.h"

namespace flotilla::model {

// Where the URDF says the parameter sidecar is.
struct SidecarRef {
  std::string written;   // the attribute as written
  std::string resolved;  // resolved against the URDF's folder
  SourceLocation where;  // of the attribute
};

// Fills model.name, mass_kg, inertia_kgm2, com_m, collision_box_m, collision_center_m and visuals
// from `text` (the URDF at `path`). Problems go to `sink`. Returns the sidecar reference when the
// URDF names one.
std::optional<SidecarRef> read_urdf(const std::string& text, const std::string& path,
                                    BoatModel& model, DiagnosticSink& sink);

}  // namespace flotilla::model

// Triangle meshes from OBJ, STL, PLY, COLLADA and glTF files via assimp, read through
// flotilla::read_file (so "builtin:" meshes work); glTF's Y-up is rotated to Z-up.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/diagnostics.h"
#include "engine/model/boat_model.h"

namespace flotilla::model {

// File extensions load_mesh accepts (lower case, without the dot).
const std::vector<std::string>& supported_mesh_extensions();

// Loads the mesh at `path` (already resolved) as triangles with per-vertex normals, Z up, in the
// file's units. `shown_name` is the path as the user wrote it. Problems are reported at `where`.
std::optional<TriangleMesh> load_mesh(const std::string& path, const std::string& shown_name,
                                      const SourceLocation& where, DiagnosticSink& sink);

// Axis-aligned bounds of a mesh; false when it has no vertices.
bool mesh_bounds(const TriangleMesh& mesh, Eigen::Vector3f& lo, Eigen::Vector3f& hi);

}  // namespace flotilla::model

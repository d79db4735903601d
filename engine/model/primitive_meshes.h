// Triangle meshes of URDF's primitive shapes (box, cylinder along z, sphere), centred on the
// origin, for drawing visuals that are not mesh files.
#pragma once

#include "engine/model/boat_model.h"

namespace flotilla::model {

TriangleMesh box_mesh(const Eigen::Vector3f& size_m);
TriangleMesh cylinder_mesh(float radius_m, float length_m, int segments = 24);
TriangleMesh sphere_mesh(float radius_m, int segments = 24, int rings = 12);

}  // namespace flotilla::model

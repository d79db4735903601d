// Static collision geometry of a world (internal to engine/physics): the shoreline as a ring of
// walls outside the water polygon, islands and obstacles as extruded triangle prisms.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/world/world_spec.h"

namespace flotilla::physics {

struct StaticBody {
  std::string name;                         // "shore", "island:<name>", "obstacle:<name>"
  std::unique_ptr<btCollisionShape> shape;  // a box (shore wall) or a compound (land)
  std::vector<std::unique_ptr<btCollisionShape>> children;
  std::unique_ptr<btRigidBody> body;
};

// One static body per polygon, not yet added to any world.
std::vector<StaticBody> build_static_bodies(const world::WorldSpec& spec);

}  // namespace flotilla::physics

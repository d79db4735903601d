// Cameras: top-down orthographic fitted to the whole world (the default), a chase camera behind one
// boat, and a free perspective view of the whole world from the south. Pure maths, no GL.
#pragma once

#include <Eigen/Core>
#include <string>

#include "engine/core/geometry.h"
#include "engine/world/world_spec.h"

namespace flotilla::render {

enum class CameraKind { kTop, kChase, kFree };

struct CameraSpec {
  CameraKind kind = CameraKind::kTop;
  std::string boat;  // chase: the boat followed
};

// "top", "chase:BOAT" or "free". Throws RenderError:
// "unknown camera 'x' (expected top, chase:BOAT or free)".
CameraSpec parse_camera(const std::string& text);
std::string to_string(const CameraSpec& camera);

// Axis-aligned box around the water polygon and every named point of the world.
struct WorldBounds {
  Vec2 min{0.0, 0.0};
  Vec2 max{1.0, 1.0};
};
WorldBounds world_bounds(const world::WorldSpec& world);

struct CameraView {
  Eigen::Matrix4d view_projection = Eigen::Matrix4d::Identity();  // world -> clip, NDC y up
  bool orthographic = true;
  double metres_per_pixel = 1.0;  // at the point looked at
  int width = 1, height = 1;
};

// The pose a chase camera follows.
struct ChaseTarget {
  Eigen::Vector3d position_m{0.0, 0.0, 0.0};
  double yaw_rad = 0.0;
};

// Top: the bounds plus a 4 % margin fill the frame with the aspect kept (x east to the right,
// y north up). Chase: 14 m behind and 7 m above the boat, looking 3 m ahead of it. Free: from the
// south-south-west, 35 deg up, far enough to see the whole bounds.
CameraView make_camera(CameraKind kind, const WorldBounds& bounds, int width, int height,
                       const ChaseTarget& target = {});

// Where a world point lands in the frame: pixel coordinates, x right, y down, (0, 0) the top-left
// corner of the top-left pixel. Points behind a perspective camera give NaN.
Eigen::Vector2d world_to_pixel(const CameraView& view, const Eigen::Vector3d& p_m);

}  // namespace flotilla::render

// Shore walls and island prisms from the world's polygons.
#include "engine/physics/static_shapes.h"

#include <cmath>

#include "engine/core/geometry.h"

namespace flotilla::physics {
namespace {

constexpr double kWallThickness_m = 2.0;
constexpr double kWallBottom_m = -2.0;
constexpr double kWallTop_m = 2.0;

std::unique_ptr<btRigidBody> make_static(btCollisionShape* shape) {
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape, btVector3(0, 0, 0));
  info.m_friction = 0.3;
  info.m_restitution = 0.2;
  return std::make_unique<btRigidBody>(info);
}

// Walls along every edge, on the side away from the water (the polygon's exterior). Each wall is
// its own body: one compound around the whole lake would overlap every boat in the broadphase.
std::vector<StaticBody> shore_walls(const Polygon& water) {
  std::vector<StaticBody> walls;
  const double orient = signed_area(water) >= 0.0 ? 1.0 : -1.0;  // +1: counter-clockwise
  const auto& p = water.points;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % n];
    const Vec2 e = b - a;
    const double len = e.norm();
    if (len <= 1e-9) continue;
    // Exterior normal: to the right of the edge for a counter-clockwise polygon.
    const Vec2 out = orient * Vec2(e.y(), -e.x()) / len;
    const Vec2 c = 0.5 * (a + b) + out * (0.5 * kWallThickness_m);
    StaticBody sb;
    sb.name = "shore";
    sb.shape = std::make_unique<btBoxShape>(btVector3(0.5 * len + 0.5 * kWallThickness_m,
                                                      0.5 * kWallThickness_m,
                                                      0.5 * (kWallTop_m - kWallBottom_m)));
    sb.body = make_static(sb.shape.get());
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(c.x(), c.y(), 0.5 * (kWallTop_m + kWallBottom_m)));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), std::atan2(e.y(), e.x())));
    sb.body->setWorldTransform(t);
    walls.push_back(std::move(sb));
  }
  return walls;
}

// Land polygon as triangle prisms (exact for concave shapes).
StaticBody land(const std::string& name, const Polygon& poly) {
  StaticBody sb;
  sb.name = name;
  auto compound = std::make_unique<btCompoundShape>();
  btTransform identity;
  identity.setIdentity();
  for (const auto& tri : triangulate(poly)) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (std::size_t k : tri) {
      hull->addPoint(btVector3(poly.points[k].x(), poly.points[k].y(), kWallBottom_m), false);
      hull->addPoint(btVector3(poly.points[k].x(), poly.points[k].y(), kWallTop_m), false);
    }
    hull->recalcLocalAabb();
    hull->setMargin(0.01);
    compound->addChildShape(identity, hull.get());
    sb.children.push_back(std::move(hull));
  }
  sb.shape = std::move(compound);
  sb.body = make_static(sb.shape.get());
  return sb;
}

}  // namespace

std::vector<StaticBody> build_static_bodies(const world::WorldSpec& spec) {
  std::vector<StaticBody> out;
  if (spec.water.points.size() >= 3) {
    for (StaticBody& wall : shore_walls(spec.water)) out.push_back(std::move(wall));
  }
  for (const auto& island : spec.islands)
    out.push_back(land("island:" + island.name, island.polygon));
  for (const auto& ob : spec.obstacles) out.push_back(land("obstacle:" + ob.name, ob.polygon));
  return out;
}

}  // namespace flotilla::physics

// Camera matrices.
#include "render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "render/render_error.h"

namespace flotilla::render {
namespace {

constexpr double kFovY = 50.0 * std::numbers::pi / 180.0;

Eigen::Matrix4d ortho(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2.0 / (r - l);
  m(1, 1) = 2.0 / (t - b);
  m(2, 2) = -2.0 / (f - n);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 3) = -(f + n) / (f - n);
  return m;
}

Eigen::Matrix4d perspective(double fov_y, double aspect, double n, double f) {
  const double k = 1.0 / std::tan(fov_y / 2.0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = k / aspect;
  m(1, 1) = k;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2.0 * f * n / (n - f);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d fwd = (target - eye).normalized();
  const Eigen::Vector3d side = fwd.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = side.cross(fwd);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = side.transpose();
  m.block<1, 3>(1, 0) = up.transpose();
  m.block<1, 3>(2, 0) = -fwd.transpose();
  m(0, 3) = -side.dot(eye);
  m(1, 3) = -up.dot(eye);
  m(2, 3) = fwd.dot(eye);
  return m;
}

void extend(WorldBounds& b, const Vec2& p) {
  b.min = b.min.cwiseMin(p);
  b.max = b.max.cwiseMax(p);
}

}  // namespace

CameraSpec parse_camera(const std::string& text) {
  if (text == "top") return {CameraKind::kTop, ""};
  if (text == "free") return {CameraKind::kFree, ""};
  if (text.starts_with("chase:") && text.size() > 6) return {CameraKind::kChase, text.substr(6)};
  throw RenderError("unknown camera '" + text + "' (expected top, chase:BOAT or free)");
}

std::string to_string(const CameraSpec& camera) {
  switch (camera.kind) {
    case CameraKind::kTop:
      return "top";
    case CameraKind::kChase:
      return "chase:" + camera.boat;
    case CameraKind::kFree:
      return "free";
  }
  return "top";
}

WorldBounds world_bounds(const world::WorldSpec& w) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  WorldBounds b{{kInf, kInf}, {-kInf, -kInf}};
  for (const Vec2& p : w.water.points) extend(b, p);
  for (const auto* list : {&w.recharge_stations, &w.assembly_points, &w.locations}) {
    for (const auto& p : *list) extend(b, p.position_m);
  }
  if (w.base_station) extend(b, w.base_station->position_m);
  if (!(b.min.x() <= b.max.x())) b = {{-50.0, -50.0}, {50.0, 50.0}};
  // A degenerate world still gets a visible square.
  const Vec2 c = 0.5 * (b.min + b.max);
  const Vec2 half = (0.5 * (b.max - b.min)).cwiseMax(Vec2(5.0, 5.0));
  return {c - half, c + half};
}

CameraView make_camera(CameraKind kind, const WorldBounds& bounds, int width, int height,
                       const ChaseTarget& target) {
  CameraView v;
  v.width = width;
  v.height = height;
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const Vec2 centre = 0.5 * (bounds.min + bounds.max);
  const Vec2 size = (bounds.max - bounds.min) * 1.08;
  switch (kind) {
    case CameraKind::kTop: {
      const double mpp = std::max(size.x() / width, size.y() / height);
      const double hw = 0.5 * mpp * width, hh = 0.5 * mpp * height;
      v.view_projection =
          ortho(centre.x() - hw, centre.x() + hw, centre.y() - hh, centre.y() + hh, -500.0, 500.0);
      v.orthographic = true;
      v.metres_per_pixel = mpp;
      break;
    }
    case CameraKind::kChase: {
      const Eigen::Vector3d fwd(std::cos(target.yaw_rad), std::sin(target.yaw_rad), 0.0);
      const Eigen::Vector3d eye = target.position_m - 14.0 * fwd + Eigen::Vector3d(0, 0, 7.0);
      const Eigen::Vector3d look = target.position_m + 3.0 * fwd;
      v.view_projection = perspective(kFovY, aspect, 0.5, 3000.0) * look_at(eye, look);
      v.orthographic = false;
      v.metres_per_pixel = 2.0 * (look - eye).norm() * std::tan(kFovY / 2.0) / height;
      break;
    }
    case CameraKind::kFree: {
      const double radius = 0.5 * size.norm();
      const double dist = radius / std::sin(kFovY / 2.0) * 0.72;  // the tilt foreshortens y
      const double elev = 35.0 * std::numbers::pi / 180.0;
      const double az = -100.0 * std::numbers::pi / 180.0;
      const Eigen::Vector3d look(centre.x(), centre.y(), 0.0);
      const Eigen::Vector3d eye =
          look + dist * Eigen::Vector3d(std::cos(elev) * std::cos(az),
                                        std::cos(elev) * std::sin(az), std::sin(elev));
      v.view_projection = perspective(kFovY, aspect, dist / 50.0, dist * 4.0) * look_at(eye, look);
      v.orthographic = false;
      v.metres_per_pixel = 2.0 * dist * std::tan(kFovY / 2.0) / height;
      break;
    }
  }
  return v;
}

Eigen::Vector2d world_to_pixel(const CameraView& view, const Eigen::Vector3d& p_m) {
  const Eigen::Vector4d clip = view.view_projection * p_m.homogeneous();
  if (clip.w() <= 0.0) {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  }
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return {(nx + 1.0) * 0.5 * view.width, (1.0 - ny) * 0.5 * view.height};
}

}  // namespace flotilla::render

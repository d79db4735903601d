// Box, cylinder and sphere meshes with outward normals and counter-clockwise (outward) winding.
#include "engine/model/primitive_meshes.h"

#include <cmath>
#include <numbers>

namespace flotilla::model {
namespace {

void add_quad(TriangleMesh& m, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
              const Eigen::Vector3f& c, const Eigen::Vector3f& d, const Eigen::Vector3f& n) {
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  for (const auto& p : {a, b, c, d}) {
    m.vertices.push_back(p);
    m.normals.push_back(n);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

}  // namespace

TriangleMesh box_mesh(const Eigen::Vector3f& size_m) {
  TriangleMesh m;
  const Eigen::Vector3f h = size_m / 2.0f;
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = sign;
      auto corner = [&](float su, float sv) {
        Eigen::Vector3f p;
        p[axis] = sign * h[axis];
        p[u] = su * h[u];
        p[v] = sv * h[v];
        return p;
      };
      if (sign > 0) {
        add_quad(m, corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1), n);
      } else {
        add_quad(m, corner(-1, -1), corner(-1, 1), corner(1, 1), corner(1, -1), n);
      }
    }
  }
  return m;
}

TriangleMesh cylinder_mesh(float radius_m, float length_m, int segments) {
  TriangleMesh m;
  const float hz = length_m / 2.0f;
  const float step = 2.0f * std::numbers::pi_v<float> / static_cast<float>(segments);
  for (int i = 0; i < segments; ++i) {
    const float a0 = step * static_cast<float>(i);
    const float a1 = step * static_cast<float>(i + 1);
    const Eigen::Vector3f p0(radius_m * std::cos(a0), radius_m * std::sin(a0), 0.0f);
    const Eigen::Vector3f p1(radius_m * std::cos(a1), radius_m * std::sin(a1), 0.0f);
    const Eigen::Vector3f up(0, 0, hz);
    const float mid = 0.5f * (a0 + a1);
    add_quad(m, p0 - up, p1 - up, p1 + up, p0 + up,
             Eigen::Vector3f(std::cos(mid), std::sin(mid), 0));
    // Caps: one triangle per segment on each end.
    for (float sign : {1.0f, -1.0f}) {
      const auto base = static_cast<std::uint32_t>(m.vertices.size());
      const Eigen::Vector3f c(0, 0, sign * hz);
      m.vertices.push_back(c);
      m.vertices.push_back(sign > 0 ? Eigen::Vector3f(p0 + up) : Eigen::Vector3f(p1 - up));
      m.vertices.push_back(sign > 0 ? Eigen::Vector3f(p1 + up) : Eigen::Vector3f(p0 - up));
      for (int k = 0; k < 3; ++k) m.normals.emplace_back(0.0f, 0.0f, sign);
      for (std::uint32_t k : {0u, 1u, 2u}) m.indices.push_back(base + k);
    }
  }
  return m;
}

TriangleMesh sphere_mesh(float radius_m, int segments, int rings) {
  TriangleMesh m;
  for (int r = 0; r <= rings; ++r) {
    const float theta =
        std::numbers::pi_v<float> * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi =
          2.0f * std::numbers::pi_v<float> * static_cast<float>(s) / static_cast<float>(segments);
      const Eigen::Vector3f n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      m.vertices.push_back(radius_m * n);
      m.normals.push_back(n);
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const auto a = static_cast<std::uint32_t>(r) * row + static_cast<std::uint32_t>(s);
      const std::uint32_t b = a + row;
      if (r != 0) {
        for (std::uint32_t k : {a, b, a + 1}) m.indices.push_back(k);
      }
      if (r != rings - 1) {
        for (std::uint32_t k : {a + 1, b, b + 1}) m.indices.push_back(k);
      }
    }
  }
  return m;
}

}  // namespace flotilla::model

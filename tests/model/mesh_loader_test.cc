// Mesh loading: glTF up-axis rotation, OBJ as is, shipped meshes closed and outward-wound,
// primitives.
#include "engine/model/mesh_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/model/boat_model.h"
#include "engine/model/primitive_meshes.h"
#include "tests/model/model_test_files.h"
#include "tests/support/source_paths.h"

namespace flotilla::model {
namespace {

// Signed volume by the divergence theorem: positive when faces are wound outwards.
double signed_volume(const TriangleMesh& m) {
  double v = 0.0;
  for (std::size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    const Eigen::Vector3d a = m.vertices[m.indices[i]].cast<double>();
    const Eigen::Vector3d b = m.vertices[m.indices[i + 1]].cast<double>();
    const Eigen::Vector3d c = m.vertices[m.indices[i + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

TriangleMesh load_ok(const std::string& path) {
  DiagnosticSink sink;
  std::optional<TriangleMesh> m = load_mesh(path, path, {path, 1, 1}, sink);
  EXPECT_FALSE(sink.has_errors()) << (sink.diagnostics().empty() ? ""
                                                                 : sink.diagnostics()[0].format());
  return m.value_or(TriangleMesh{});
}

// One triangle in the glTF's x-y plane (Y up): (0,0,0), (1,0,0), (0,1,0), data in a data: URI.
const char* kTriangleGltf = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "buffers": [{"byteLength": 36,
               "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]}]
})";

TEST(MeshLoader, GltfIsRotatedFromYUpToZUp) {
  const std::string path = testing::add_builtin_file("mesh/triangle.gltf", kTriangleGltf);
  const TriangleMesh m = load_ok(path);
  ASSERT_EQ(m.indices.size(), 3u);
  ASSERT_EQ(m.vertices.size(), 3u);
  // glTF's up (+y) becomes +z; glTF's +z becomes -y.
  std::vector<Eigen::Vector3f> v;
  for (auto i : m.indices) v.push_back(m.vertices[i]);
  EXPECT_TRUE(v[0].isApprox(Eigen::Vector3f(0, 0, 0)) || v[0].norm() < 1e-6f);
  EXPECT_TRUE(v[1].isApprox(Eigen::Vector3f(1, 0, 0)));
  EXPECT_TRUE(v[2].isApprox(Eigen::Vector3f(0, 0, 1)));
  // The triangle's normal was +z in the file, so it is -y now.
  EXPECT_TRUE(m.normals[m.indices[0]].isApprox(Eigen::Vector3f(0, -1, 0), 1e-5f))
      << m.normals[m.indices[0]].transpose();
}

TEST(MeshLoader, ObjKeepsItsAxes) {
  const std::string path =
      testing::add_builtin_file("mesh/triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const TriangleMesh m = load_ok(path);
  ASSERT_EQ(m.indices.size(), 3u);
  EXPECT_TRUE(m.vertices[m.indices[2]].isApprox(Eigen::Vector3f(0, 1, 0)));
  EXPECT_TRUE(m.normals[m.indices[0]].isApprox(Eigen::Vector3f(0, 0, 1), 1e-5f));
}

// COLLADA with <up_axis>Y_UP</up_axis>: taken as written (ROS convention), not re-oriented.
const char* kTriangleDae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri">
      <mesh>
        <source id="pos">
          <float_array id="pos-array" count="9">0 0 0 1 0 0 0 1 0</float_array>
          <technique_common>
            <accessor source="#pos-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#verts" offset="0"/><p>0 1 2</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="n"><instance_geometry url="#tri"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

TEST(MeshLoader, ColladaIsTakenAsWritten) {
  const TriangleMesh m = load_ok(testing::add_builtin_file("mesh/triangle.dae", kTriangleDae));
  ASSERT_EQ(m.indices.size(), 3u);
  Eigen::Vector3f lo, hi;
  ASSERT_TRUE(mesh_bounds(m, lo, hi));
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3f(1, 1, 0))) << hi.transpose();
}

TEST(MeshLoader, QuadsAreTriangulated) {
  const std::string path =
      testing::add_builtin_file("mesh/quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  EXPECT_EQ(load_ok(path).indices.size(), 6u);
}

TEST(MeshLoader, ShippedMeshesAreClosedAndWoundOutwards) {
  const std::string dir = test_support::source_dir() + "/models/airboat/meshes/";
  const TriangleMesh hull = load_ok(dir + "hull.obj");
  EXPECT_EQ(hull.indices.size() / 3, 420u);
  const double hull_volume = signed_volume(hull);
  // Less than the 1.0 x 0.5 x 0.2 m box (bow taper and rocker), more than half of it.
  EXPECT_GT(hull_volume, 0.05);
  EXPECT_LT(hull_volume, 0.1);
  const TriangleMesh guard = load_ok(dir + "fan_guard.obj");
  EXPECT_EQ(guard.indices.size() / 3, 420u);
  EXPECT_GT(signed_volume(guard), 0.0);
}

TEST(MeshLoader, BoundsOfAnEmptyMesh) {
  Eigen::Vector3f lo, hi;
  EXPECT_FALSE(mesh_bounds(TriangleMesh{}, lo, hi));
}

TEST(PrimitiveMeshes, VolumesAndWinding) {
  const TriangleMesh box = box_mesh(Eigen::Vector3f(1.0f, 0.5f, 0.2f));
  EXPECT_EQ(box.indices.size(), 36u);
  EXPECT_NEAR(signed_volume(box), 0.1, 1e-6);
  const TriangleMesh cyl = cylinder_mesh(0.1f, 0.3f, 24);
  const double polygon_area = 0.5 * 24 * 0.01 * std::sin(2 * std::numbers::pi / 24);
  EXPECT_NEAR(signed_volume(cyl), polygon_area * 0.3, 1e-6);
  const TriangleMesh sphere = sphere_mesh(0.5f, 32, 16);
  EXPECT_NEAR(signed_volume(sphere), 4.0 / 3.0 * std::numbers::pi * 0.125, 0.01);
  EXPECT_GT(signed_volume(sphere), 0.0);
}

}  // namespace
}  // namespace flotilla::model

// Loading the shipped boat models: every parameter against its file, meshes, builtin: paths.
#include <gtest/gtest.h>

#include <numbers>

#include "engine/model/boat_model.h"
#include "engine/model/mesh_loader.h"
#include "tests/model/model_test_files.h"
#include "tests/support/source_paths.h"

namespace flotilla::model {
namespace {

const std::string kSource = test_support::source_dir();

TEST(ModelLoad, AirboatRigidBodyAndGeometry) {
  const BoatModel m = load_boat_model(kSource + "/models/airboat/airboat.urdf");
  EXPECT_EQ(m.name, "airboat");
  EXPECT_EQ(m.source_path, kSource + "/models/airboat/airboat.urdf");
  EXPECT_DOUBLE_EQ(m.mass_kg, 10.0);
  EXPECT_EQ(m.inertia_kgm2, Eigen::Vector3d(0.25, 0.9, 1.0));
  EXPECT_EQ(m.com_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(m.collision_box_m, Eigen::Vector3d(1.0, 0.5, 0.2));
  EXPECT_TRUE(m.collision_center_m.isApprox(Eigen::Vector3d(0, 0, 0.05)));

  ASSERT_EQ(m.visuals.size(), 2u);
  const VisualPart& hull = m.visuals[0];
  EXPECT_EQ(hull.link, "base_link");
  EXPECT_EQ(hull.mesh_path, kSource + "/models/airboat/meshes/hull.obj");
  EXPECT_EQ(hull.mesh.indices.size(), 3u * 420u);
  EXPECT_EQ(hull.mesh.normals.size(), hull.mesh.vertices.size());
  EXPECT_TRUE(hull.rgba.isApprox(Eigen::Vector4f(0.92f, 0.92f, 0.88f, 1.0f)));
  EXPECT_TRUE(hull.origin.isApprox(Eigen::Isometry3d::Identity()));
  Eigen::Vector3f lo, hi;
  ASSERT_TRUE(mesh_bounds(hull.mesh, lo, hi));
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3f(-0.5f, -0.25f, -0.05f), 1e-4f)) << lo.transpose();
  EXPECT_NEAR(hi.x(), 0.5f, 1e-4f);
  EXPECT_NEAR(hi.y(), 0.25f, 1e-4f);
  EXPECT_NEAR(hi.z(), 0.17f, 1e-4f);  // deck at 0.15 with a sheer rising 2 cm to the bow

  const VisualPart& guard = m.visuals[1];
  EXPECT_EQ(guard.mesh_path, kSource + "/models/airboat/meshes/fan_guard.obj");
  EXPECT_EQ(guard.mesh.indices.size(), 3u * 420u);
  EXPECT_TRUE(guard.origin.translation().isApprox(Eigen::Vector3d(-0.40, 0.0, 0.35)));
  EXPECT_TRUE(guard.rgba.isApprox(Eigen::Vector4f(0.25f, 0.27f, 0.30f, 1.0f)));
  ASSERT_TRUE(mesh_bounds(guard.mesh, lo, hi));
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3f(-0.05f, -0.172f, -0.20f), 1e-4f)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3f(0.04f, 0.172f, 0.172f), 1e-4f)) << hi.transpose();
}

TEST(ModelLoad, AirboatSidecarParameters) {
  const BoatModel m = load_boat_model(kSource + "/models/airboat/airboat.urdf");
  EXPECT_DOUBLE_EQ(m.hull.length_m, 1.0);
  EXPECT_DOUBLE_EQ(m.hull.beam_m, 0.5);
  EXPECT_DOUBLE_EQ(m.hull.height_m, 0.20);
  EXPECT_DOUBLE_EQ(m.hull.bottom_z_m, -0.05);
  EXPECT_EQ(m.hull.columns_x, 6);
  EXPECT_EQ(m.hull.columns_y, 3);

  const Hydrodynamics& h = m.hydro;
  EXPECT_DOUBLE_EQ(h.water_density_kgpm3, 1000.0);
  EXPECT_DOUBLE_EQ(h.x_u, 5.0);
  EXPECT_DOUBLE_EQ(h.x_uu, 2.5);
  EXPECT_DOUBLE_EQ(h.y_v, 2.0);
  EXPECT_DOUBLE_EQ(h.z_w, 170.0);
  EXPECT_DOUBLE_EQ(h.k_p, 2.0);
  EXPECT_DOUBLE_EQ(h.m_q, 15.0);
  EXPECT_DOUBLE_EQ(h.n_r, 1.7);
  EXPECT_DOUBLE_EQ(h.n_rr, 17.0);
  EXPECT_DOUBLE_EQ(h.crossflow_cd, 0.56);
  EXPECT_EQ(h.crossflow_strips, 20);
  EXPECT_TRUE(h.added_mass);
  EXPECT_DOUBLE_EQ(h.k_x, 0.91);
  EXPECT_DOUBLE_EQ(h.k_y, 0.40);
  EXPECT_DOUBLE_EQ(h.k_yaw, 0.37);

  const Actuators& a = m.actuators;
  EXPECT_EQ(a.layout, ActuatorLayout::kVectored);
  EXPECT_DOUBLE_EQ(a.max_vector_angle_rad, 40.0 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(a.vector_rate_radps, 2.0);
  ASSERT_EQ(a.fans.size(), 1u);
  const Fan& f = a.fans[0];
  EXPECT_EQ(f.name, "fan");
  EXPECT_EQ(f.position_m, Eigen::Vector3d(-0.40, 0.0, 0.35));
  EXPECT_DOUBLE_EQ(f.diameter_m, 0.30);
  EXPECT_DOUBLE_EQ(f.thrust_coeff, 0.10);
  EXPECT_DOUBLE_EQ(f.power_coeff, 0.05);
  EXPECT_DOUBLE_EQ(f.max_speed_rps, 150.0);
  EXPECT_DOUBLE_EQ(f.motor_tau_s, 0.15);
  EXPECT_DOUBLE_EQ(f.advance_ratio_zero, 0.7);
  EXPECT_DOUBLE_EQ(f.air_density_kgpm3, 1.225);
  EXPECT_EQ(f.spin_direction, 1);
  EXPECT_DOUBLE_EQ(f.electrical_efficiency, 0.6);

  EXPECT_DOUBLE_EQ(m.wind.c_x, 0.07);
  EXPECT_DOUBLE_EQ(m.wind.c_y, 0.09);
  EXPECT_DOUBLE_EQ(m.wind.c_n, 0.01);

  const BatteryParams& b = m.battery;
  EXPECT_EQ(b.kind, BatteryModelKind::kDistance);
  EXPECT_DOUBLE_EQ(b.capacity, 100.0);
  EXPECT_DOUBLE_EQ(b.units_per_m, 0.05);
  EXPECT_DOUBLE_EQ(b.interval_s, 1.0);
  EXPECT_DOUBLE_EQ(b.noise, 0.1);
  EXPECT_DOUBLE_EQ(b.low_fraction, 0.3);
  EXPECT_DOUBLE_EQ(b.critical_fraction, 0.15);

  const ControlParams& c = m.control;
  EXPECT_DOUBLE_EQ(c.cruise_speed_mps, 1.5);
  EXPECT_DOUBLE_EQ(c.acceptance_radius_m, 2.0);
  EXPECT_DOUBLE_EQ(c.lookahead_m, 4.0);
  EXPECT_DOUBLE_EQ(c.los_lookahead_m, 8.0);
  EXPECT_EQ(c.guidance, Guidance::kPivotTurns);
  EXPECT_DOUBLE_EQ(c.heading_kp, 2.0);
  EXPECT_DOUBLE_EQ(c.heading_kd, 0.8);
  EXPECT_DOUBLE_EQ(c.speed_kp, 0.8);
  EXPECT_DOUBLE_EQ(c.station_radius_m, 3.0);
  EXPECT_DOUBLE_EQ(c.station_hysteresis_m, 1.5);
}

TEST(ModelLoad, TwinAirboatIsDifferentialWithSharedMeshes) {
  const BoatModel m = load_boat_model(kSource + "/models/airboat_twin/airboat_twin.urdf");
  EXPECT_EQ(m.name, "airboat_twin");
  EXPECT_DOUBLE_EQ(m.mass_kg, 10.5);
  EXPECT_EQ(m.inertia_kgm2, Eigen::Vector3d(0.30, 0.95, 1.08));
  EXPECT_EQ(m.collision_box_m, Eigen::Vector3d(1.0, 0.5, 0.2));

  ASSERT_EQ(m.visuals.size(), 3u);
  EXPECT_EQ(m.visuals[0].mesh_path, kSource + "/models/airboat/meshes/hull.obj");
  for (int i : {1, 2}) {
    EXPECT_EQ(m.visuals[i].mesh_path, kSource + "/models/airboat/meshes/fan_guard.obj");
    EXPECT_TRUE(m.visuals[i].scale.isApprox(Eigen::Vector3d::Constant(0.85)));
    EXPECT_EQ(m.visuals[i].mesh.indices.size(), 3u * 420u);
  }
  EXPECT_TRUE(m.visuals[1].origin.translation().isApprox(Eigen::Vector3d(-0.40, 0.15, 0.32)));
  EXPECT_TRUE(m.visuals[2].origin.translation().isApprox(Eigen::Vector3d(-0.40, -0.15, 0.32)));

  const Actuators& a = m.actuators;
  EXPECT_EQ(a.layout, ActuatorLayout::kDifferential);
  ASSERT_EQ(a.fans.size(), 2u);
  EXPECT_EQ(a.fans[0].name, "left");
  EXPECT_EQ(a.fans[1].name, "right");
  EXPECT_EQ(a.fans[0].position_m, Eigen::Vector3d(-0.40, 0.15, 0.32));
  EXPECT_EQ(a.fans[1].position_m, Eigen::Vector3d(-0.40, -0.15, 0.32));
  for (const Fan& f : a.fans) {
    EXPECT_DOUBLE_EQ(f.diameter_m, 0.25);
    EXPECT_DOUBLE_EQ(f.thrust_coeff, 0.10);  // left out: defaults
    EXPECT_DOUBLE_EQ(f.max_speed_rps, 150.0);
    EXPECT_DOUBLE_EQ(f.motor_tau_s, 0.15);
  }
  EXPECT_EQ(a.fans[0].spin_direction, 1);
  EXPECT_EQ(a.fans[1].spin_direction, -1);

  EXPECT_EQ(m.battery.kind, BatteryModelKind::kEnergy);
  EXPECT_DOUBLE_EQ(m.battery.capacity, 237.0);
  EXPECT_DOUBLE_EQ(m.battery.hotel_load_w, 5.0);
  EXPECT_DOUBLE_EQ(m.battery.low_fraction, 0.3);
  EXPECT_DOUBLE_EQ(m.battery.critical_fraction, 0.15);
  EXPECT_DOUBLE_EQ(m.control.heading_kp, 1.5);
  EXPECT_DOUBLE_EQ(m.control.heading_kd, 0.6);
  EXPECT_DOUBLE_EQ(m.control.cruise_speed_mps, 1.5);  // default
  EXPECT_DOUBLE_EQ(m.hydro.x_u, 5.0);                 // no hydrodynamics section: defaults
  EXPECT_DOUBLE_EQ(m.wind.c_y, 0.09);
}

TEST(ModelLoad, FromBuiltinFiles) {
  testing::register_shipped_models();
  const BoatModel from_disk = load_boat_model(kSource + "/models/airboat/airboat.urdf");
  const BoatModel m = load_boat_model("builtin:models/airboat/airboat.urdf");
  EXPECT_EQ(m.source_path, "builtin:models/airboat/airboat.urdf");
  ASSERT_EQ(m.visuals.size(), 2u);
  EXPECT_EQ(m.visuals[0].mesh_path, "builtin:models/airboat/meshes/hull.obj");
  EXPECT_EQ(m.visuals[0].mesh.vertices, from_disk.visuals[0].mesh.vertices);
  EXPECT_EQ(m.visuals[1].mesh.indices, from_disk.visuals[1].mesh.indices);
  EXPECT_EQ(m.actuators.fans[0].position_m, from_disk.actuators.fans[0].position_m);

  const BoatModel twin = load_boat_model("builtin:models/airboat_twin/airboat_twin.urdf");
  EXPECT_EQ(twin.visuals[1].mesh_path, "builtin:models/airboat/meshes/fan_guard.obj");
  EXPECT_EQ(twin.actuators.layout, ActuatorLayout::kDifferential);
}

TEST(ModelLoad, OmittedSidecarKeysKeepTheNoteDefaults) {
  const std::string urdf = testing::add_builtin_file(
      "defaults/boat.urdf",
      testing::urdf_with_link("    <inertial><mass value=\"8\"/>"
                              "<inertia ixx=\"0.2\" ixy=\"0\" ixz=\"0\" iyy=\"0.7\" iyz=\"0\" "
                              "izz=\"0.8\"/></inertial>\n"
                              "    <collision><geometry><box size=\"0.9 0.4 0.2\"/></geometry>"
                              "</collision>\n"));
  testing::add_builtin_file("defaults/boat.yaml", "# nothing set\n");
  const BoatModel m = load_boat_model(urdf);
  const BoatModel d = default_boat_model();
  EXPECT_DOUBLE_EQ(m.mass_kg, 8.0);
  EXPECT_EQ(m.collision_box_m, Eigen::Vector3d(0.9, 0.4, 0.2));
  EXPECT_TRUE(m.visuals.empty());
  EXPECT_DOUBLE_EQ(m.hydro.z_w, d.hydro.z_w);
  EXPECT_DOUBLE_EQ(m.hydro.n_rr, 17.0);
  EXPECT_EQ(m.actuators.layout, ActuatorLayout::kVectored);
  ASSERT_EQ(m.actuators.fans.size(), 1u);
  EXPECT_DOUBLE_EQ(m.actuators.fans[0].diameter_m, 0.30);
  EXPECT_DOUBLE_EQ(m.battery.units_per_m, 0.05);
  EXPECT_DOUBLE_EQ(m.control.lookahead_m, 4.0);
}

TEST(ModelLoad, PrimitiveVisualsAndCollisionUnion) {
  const std::string urdf = testing::add_builtin_file(
      "primitives/boat.urdf",
      testing::urdf_with_link(
          "    <inertial><mass value=\"5\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.2\" "
          "iyz=\"0\" izz=\"0.25\"/>"
          "</inertial>\n"
          "    <visual><geometry><box size=\"1 0.5 0.2\"/></geometry></visual>\n"
          "    <visual><geometry><cylinder radius=\"0.1\" length=\"0.3\"/></geometry></visual>\n"
          "    <visual><geometry><sphere radius=\"0.05\"/></geometry></visual>\n"
          "    <collision><origin xyz=\"0.1 0 0\"/><geometry><box size=\"1 0.5 0.2\"/></geometry>"
          "</collision>\n"
          "    <collision><origin xyz=\"0 0 0.2\"/><geometry><sphere radius=\"0.1\"/></geometry>"
          "</collision>\n"));
  testing::add_builtin_file("primitives/boat.yaml", "");
  const BoatModel m = load_boat_model(urdf);
  ASSERT_EQ(m.visuals.size(), 3u);
  EXPECT_EQ(m.visuals[0].mesh.indices.size(), 36u);
  EXPECT_EQ(m.visuals[0].mesh_path, "");
  Eigen::Vector3f lo, hi;
  ASSERT_TRUE(mesh_bounds(m.visuals[1].mesh, lo, hi));
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3f(0.1f, 0.1f, 0.15f), 1e-5f));
  EXPECT_FALSE(m.visuals[2].mesh.indices.empty());
  // x: -0.4 .. 0.6, y: -0.25 .. 0.25, z: -0.1 .. 0.3
  EXPECT_TRUE(m.collision_box_m.isApprox(Eigen::Vector3d(1.0, 0.5, 0.4)));
  EXPECT_TRUE(m.collision_center_m.isApprox(Eigen::Vector3d(0.1, 0.0, 0.1)));
}

}  // namespace
}  // namespace flotilla::model

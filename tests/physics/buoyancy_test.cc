// Point-column hydrostatics: total force, symmetry and restoring torque.
#include "engine/physics/buoyancy.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace flotilla::physics {
namespace {

TEST(Buoyancy, ColumnsCoverTheWaterplane) {
  const model::BoatModel m = model::default_boat_model();
  const BuoyancyColumns c = make_columns(m);
  EXPECT_EQ(c.bottoms_m.size(), 18u);
  EXPECT_NEAR(c.area_m2 * 18, m.hull.length_m * m.hull.beam_m, 1e-12);
  EXPECT_NEAR(equilibrium_draft_m(m), 0.020, 1e-12);
}

TEST(Buoyancy, LevelHullAtDepthHasNoTorque) {
  const model::BoatModel m = model::default_boat_model();
  const BuoyancyColumns c = make_columns(m);
  Eigen::Vector3d f, t;
  const double draft = 0.02;
  buoyancy_wrench(c, 1000.0 * 9.81, {0, 0, -draft - m.hull.bottom_z_m}, Eigen::Matrix3d::Identity(),
                  0.0, f, t);
  EXPECT_NEAR(f.z(), 1000.0 * 9.81 * 0.5 * draft, 1e-9);
  EXPECT_NEAR(t.norm(), 0.0, 1e-9);
}

TEST(Buoyancy, RolledHullIsPushedBack) {
  const model::BoatModel m = model::default_boat_model();
  const BuoyancyColumns c = make_columns(m);
  Eigen::Vector3d f, t;
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
  buoyancy_wrench(c, 1000.0 * 9.81, {0, 0, 0.03}, rot, 0.0, f, t);
  EXPECT_LT(t.x(), 0.0);  // positive roll -> negative restoring roll torque
}

}  // namespace
}  // namespace flotilla::physics

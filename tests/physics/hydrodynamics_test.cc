// Each force term against its formula (hydrodynamics note).
#include "engine/physics/hydrodynamics.h"

#include <gtest/gtest.h>

namespace flotilla::physics {
namespace {

TEST(Damping, LinearPlusQuadraticKeepsSign) {
  model::Hydrodynamics h;
  const Wrench fwd = damping(h, {2.0, 0.5, 0.1}, {0.2, 0.3, 0.4}, true);
  EXPECT_DOUBLE_EQ(fwd.force.x(), -(5.0 * 2.0 + 2.5 * 4.0));
  EXPECT_DOUBLE_EQ(fwd.force.y(), -2.0 * 0.5);
  EXPECT_DOUBLE_EQ(fwd.force.z(), -170.0 * 0.1);
  EXPECT_DOUBLE_EQ(fwd.torque.x(), -2.0 * 0.2);
  EXPECT_DOUBLE_EQ(fwd.torque.y(), -15.0 * 0.3);
  EXPECT_DOUBLE_EQ(fwd.torque.z(), -(1.7 * 0.4 + 17.0 * 0.16));
  const Wrench back = damping(h, {-2.0, 0, 0}, {0, 0, -0.4}, false);
  EXPECT_DOUBLE_EQ(back.force.x(), 20.0);  // |u|u keeps the sign
  EXPECT_DOUBLE_EQ(back.torque.z(), 1.7 * 0.4 + 17.0 * 0.16);
  EXPECT_DOUBLE_EQ(back.force.z(), 0.0);  // planar: no heave/roll/pitch terms
}

TEST(Crossflow, PureSwayMatchesClosedForm) {
  model::Hydrodynamics h;
  // r = 0: Y = -1/2 rho T Cd L |v| v, N = 0 by symmetry.
  const double L = 1.0, T = 0.02, v = 0.3;
  const Eigen::Vector2d yn = crossflow(h, L, T, v, 0.0);
  EXPECT_NEAR(yn.x(), -0.5 * 1000.0 * T * 0.56 * L * v * v, 1e-12);
  EXPECT_NEAR(yn.y(), 0.0, 1e-12);
}

TEST(Crossflow, PureYawMatchesIntegral) {
  model::Hydrodynamics h;
  h.crossflow_strips = 2000;  // near the exact integral
  // v = 0: Y = 0, N = -1/2 rho T Cd r|r| int x^3 sign... = -1/2 rho T Cd r|r| L^4/32.
  const double L = 1.0, T = 0.02, r = 0.5;
  const Eigen::Vector2d yn = crossflow(h, L, T, 0.0, r);
  EXPECT_NEAR(yn.x(), 0.0, 1e-9);
  EXPECT_NEAR(yn.y(), -0.5 * 1000.0 * T * 0.56 * r * r * L * L * L * L / 32.0, 1e-6);
}

TEST(WindDrag, FormulaAndSigns) {
  model::WindDrag w;
  const Eigen::Vector3d f = wind_drag(w, {-3.0, 2.0});
  EXPECT_DOUBLE_EQ(f.x(), -0.07 * 9.0);
  EXPECT_DOUBLE_EQ(f.y(), 0.09 * 4.0);
  EXPECT_DOUBLE_EQ(f.z(), -2.0 * 0.01 * -3.0 * 2.0);
}

}  // namespace
}  // namespace flotilla::physics

// Inertia tensor validation.
#include "engine/model/inertia.h"

#include <gtest/gtest.h>

namespace flotilla::model {
namespace {

TEST(Inertia, DiagonalTensorGivesItsMoments) {
  const InertiaCheck c = check_inertia(Eigen::Vector3d(0.25, 0.9, 1.0).asDiagonal());
  ASSERT_TRUE(c.moments_kgm2);
  EXPECT_EQ(*c.moments_kgm2, Eigen::Vector3d(0.25, 0.9, 1.0));
}

TEST(Inertia, ThinRodAtTheTriangleLimitIsAccepted) {
  // A flat plate: Izz = Ixx + Iyy exactly.
  const InertiaCheck c = check_inertia(Eigen::Vector3d(0.2, 0.8, 1.0).asDiagonal());
  EXPECT_TRUE(c.moments_kgm2);
}

TEST(Inertia, Rejections) {
  EXPECT_EQ(check_inertia(Eigen::Vector3d(0.0, 0.9, 1.0).asDiagonal()).problem.message,
            "inertia tensor is not positive definite (principal moments 0, 0.9, 1 kg m^2)");
  EXPECT_EQ(check_inertia(Eigen::Vector3d(0.1, 0.2, 0.5).asDiagonal()).problem.message,
            "inertia tensor violates the triangle inequality: principal moments 0.1, 0.2, 0.5 "
            "kg m^2, but 0.1 + 0.2 < 0.5");
  Eigen::Matrix3d off = Eigen::Vector3d(0.5, 0.9, 1.0).asDiagonal();
  off(1, 2) = off(2, 1) = 0.01;
  EXPECT_EQ(check_inertia(off).problem.message,
            "inertia tensor has products of inertia in the body frame (ixy=0, ixz=0, iyz=0.01)");
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(0, 0) = std::nan("");
  EXPECT_EQ(check_inertia(nan).problem.message, "inertia tensor has a non-finite entry");
}

TEST(Inertia, PositiveDiagonalButIndefiniteTensor) {
  Eigen::Matrix3d m = Eigen::Vector3d(1.0, 1.0, 1.5).asDiagonal();
  m(0, 1) = m(1, 0) = 2.0;  // eigenvalues -1, 3, 1.5
  EXPECT_EQ(check_inertia(m).problem.message,
            "inertia tensor is not positive definite (principal moments -1, 1.5, 3 kg m^2)");
}

}  // namespace
}  // namespace flotilla::model

// Inertia tensor checks with Eigen's symmetric eigen-solver.
#include "engine/model/inertia.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

namespace flotilla::model {

std::string format_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

InertiaCheck check_inertia(const Eigen::Matrix3d& inertia) {
  InertiaCheck out;
  if (!inertia.allFinite()) {
    out.problem = {"inertia tensor has a non-finite entry", ""};
    return out;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  const Eigen::Vector3d p = solver.eigenvalues();  // ascending
  const std::string listed = format_g(p[0]) + ", " + format_g(p[1]) + ", " + format_g(p[2]);
  if (!(p[0] > 0.0)) {
    out.problem = {
        "inertia tensor is not positive definite (principal moments " + listed + " kg m^2)",
        "every principal moment of inertia must be > 0"};
    return out;
  }
  const double tolerance = 1e-9 * p.sum();
  if (p[0] + p[1] < p[2] - tolerance) {
    out.problem = {"inertia tensor violates the triangle inequality: principal moments " + listed +
                       " kg m^2, but " + format_g(p[0]) + " + " + format_g(p[1]) + " < " +
                       format_g(p[2]),
                   "no rigid body has one principal moment larger than the sum of the other two"};
    return out;
  }
  const double off =
      std::max({std::abs(inertia(0, 1)), std::abs(inertia(0, 2)), std::abs(inertia(1, 2))});
  if (off > 1e-6 * inertia.diagonal().maxCoeff()) {
    out.problem = {
        "inertia tensor has products of inertia in the body frame (ixy=" + format_g(inertia(0, 1)) +
            ", ixz=" + format_g(inertia(0, 2)) + ", iyz=" + format_g(inertia(1, 2)) + ")",
        "Flotilla needs the principal axes along the body axes (x forward, y left, z "
        "up): set ixy, ixz and iyz to 0 and the <inertial> origin's rpy to 0"};
    return out;
  }
  out.moments_kgm2 = inertia.diagonal();
  return out;
}

}  // namespace flotilla::model

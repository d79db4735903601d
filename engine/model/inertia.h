// Validation of a rigid body's inertia tensor: positive definite, triangle inequality, and
// principal axes along the body axes (Flotilla's physics takes a diagonal inertia).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace flotilla::model {

struct InertiaProblem {
  std::string message;
  std::string hint;
};

// The diagonal (Ixx, Iyy, Izz) of `inertia_kgm2` (symmetric, about the CoM, in body axes) when it
// is a physically valid tensor whose principal axes are the body axes; otherwise the problem.
struct InertiaCheck {
  std::optional<Eigen::Vector3d> moments_kgm2;
  InertiaProblem problem;
};
InertiaCheck check_inertia(const Eigen::Matrix3d& inertia_kgm2);

// "%g" formatting for numbers in messages.
std::string format_g(double v);

}  // namespace flotilla::model

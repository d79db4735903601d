// Point-column hydrostatics: a k x l grid of vertical columns on the hull bottom plane; column i
// with plan area A_i and height H_i pushes up with rho g A_i d_i at the centre of its wetted part,
// d_i = clamp(h_water - z_i, 0, H_i). Symmetric by construction; handles large angles.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/model/boat_model.h"

namespace flotilla::physics {

struct BuoyancyColumns {
  std::vector<Eigen::Vector3d> bottoms_m;  // column bottom centres, body frame relative to the CoM
  double area_m2 = 0.0;                    // plan area of each column
  double height_m = 0.0;                   // H_i
};

BuoyancyColumns make_columns(const model::BoatModel& m);

// Equilibrium draft in calm water: m / (rho A_w).
double equilibrium_draft_m(const model::BoatModel& m);

// Total buoyancy force and torque about the CoM, both in the WORLD frame, for the CoM at `com_w`
// with rotation `rot_w` (body -> world) and a flat water surface at height `water_z_m`.
void buoyancy_wrench(const BuoyancyColumns& c, double rho_g, const Eigen::Vector3d& com_w,
                     const Eigen::Matrix3d& rot_w, double water_z_m, Eigen::Vector3d& force_w,
                     Eigen::Vector3d& torque_w);

}  // namespace flotilla::physics

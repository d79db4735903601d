// Column layout and the hydrostatic wrench.
#include "engine/physics/buoyancy.h"

#include <algorithm>

namespace flotilla::physics {

BuoyancyColumns make_columns(const model::BoatModel& m) {
  BuoyancyColumns c;
  const int nx = std::max(1, m.hull.columns_x);
  const int ny = std::max(1, m.hull.columns_y);
  const double dx = m.hull.length_m / nx, dy = m.hull.beam_m / ny;
  c.area_m2 = dx * dy;
  c.height_m = m.hull.height_m;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const Eigen::Vector3d p(-0.5 * m.hull.length_m + (i + 0.5) * dx,
                              -0.5 * m.hull.beam_m + (j + 0.5) * dy, m.hull.bottom_z_m);
      c.bottoms_m.push_back(p - m.com_m);
    }
  }
  return c;
}

double equilibrium_draft_m(const model::BoatModel& m) {
  return m.mass_kg / (m.hydro.water_density_kgpm3 * m.hull.length_m * m.hull.beam_m);
}

void buoyancy_wrench(const BuoyancyColumns& c, double rho_g, const Eigen::Vector3d& com_w,
                     const Eigen::Matrix3d& rot_w, double water_z_m, Eigen::Vector3d& force_w,
                     Eigen::Vector3d& torque_w) {
  double fz = 0.0;
  double tx = 0.0, ty = 0.0;
  const double k = rho_g * c.area_m2;
  for (const auto& b : c.bottoms_m) {
    const Eigen::Vector3d arm = rot_w * b;  // column bottom relative to the CoM, world frame
    const double depth = std::clamp(water_z_m - (com_w.z() + arm.z()), 0.0, c.height_m);
    if (depth <= 0.0) continue;
    const double f = k * depth;
    // Applied at the centre of the wetted part: arm + (0, 0, depth/2); torque = r x (0, 0, f).
    fz += f;
    tx += arm.y() * f;
    ty -= arm.x() * f;
  }
  force_w = Eigen::Vector3d(0.0, 0.0, fz);
  torque_w = Eigen::Vector3d(tx, ty, 0.0);
}

}  // namespace flotilla::physics

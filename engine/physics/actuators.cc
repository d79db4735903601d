// Fan and servo dynamics and the resulting thrust wrench.
#include "engine/physics/actuators.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flotilla::physics {

double fan_thrust_n(const model::Fan& fan, double n_rps, double inflow_mps) {
  const double an = std::abs(n_rps);
  if (an < 1e-9) return 0.0;
  double factor = 1.0;
  if (fan.advance_ratio_zero > 0.0) {
    const double j = inflow_mps / (an * fan.diameter_m);
    factor = std::clamp(1.0 - j / fan.advance_ratio_zero, 0.0, 1.0);
  }
  const double d2 = fan.diameter_m * fan.diameter_m;
  return fan.thrust_coeff * fan.air_density_kgpm3 * n_rps * an * d2 * d2 * factor;
}

double fan_shaft_power_w(const model::Fan& fan, double n_rps) {
  const double an = std::abs(n_rps);
  const double d = fan.diameter_m;
  return fan.power_coeff * fan.air_density_kgpm3 * an * an * an * d * d * d * d * d;
}

double fan_speed_for_thrust(const model::Fan& fan, double thrust_n) {
  const double d2 = fan.diameter_m * fan.diameter_m;
  const double k = fan.thrust_coeff * fan.air_density_kgpm3 * d2 * d2;
  if (k <= 0.0) return 0.0;
  const double n = std::sqrt(std::abs(thrust_n) / k);
  return std::copysign(std::min(n, fan.max_speed_rps), thrust_n);
}

void advance_actuators(const model::Actuators& a, const ActuatorCommand& cmd, bool powered,
                       double dt_s, ActuatorState& state) {
  const std::size_t nfans = std::min<std::size_t>(a.fans.size(), 2);
  if (state.lag_dt_s != dt_s) {
    state.lag_dt_s = dt_s;
    for (std::size_t i = 0; i < nfans; ++i) {
      const double tau = a.fans[i].motor_tau_s;
      state.lag_alpha[i] = tau > 0.0 ? 1.0 - std::exp(-dt_s / tau) : 1.0;
    }
  }
  for (std::size_t i = 0; i < nfans; ++i) {
    const model::Fan& fan = a.fans[i];
    const double frac = powered ? std::clamp(cmd.fan_fraction[i], -1.0, 1.0) : 0.0;
    const double target = frac * fan.max_speed_rps;
    state.fan_speed_rps[i] += (target - state.fan_speed_rps[i]) * state.lag_alpha[i];
  }
  if (a.layout == model::ActuatorLayout::kVectored) {
    const double target =
        std::clamp(cmd.vector_angle_rad, -a.max_vector_angle_rad, a.max_vector_angle_rad);
    const double max_step = a.vector_rate_radps * dt_s;
    state.vector_angle_rad += std::clamp(target - state.vector_angle_rad, -max_step, max_step);
  }
}

Wrench actuator_wrench(const model::Actuators& a, const Eigen::Vector3d& com_m, double u_air_mps,
                       ActuatorState& state) {
  Wrench w;
  state.shaft_power_w = 0.0;
  state.electrical_power_w = 0.0;
  const std::size_t nfans = std::min<std::size_t>(a.fans.size(), 2);
  for (std::size_t i = 0; i < nfans; ++i) {
    const model::Fan& fan = a.fans[i];
    const double angle =
        a.layout == model::ActuatorLayout::kVectored ? state.vector_angle_rad : 0.0;
    const Eigen::Vector3d axis(std::cos(angle), std::sin(angle), 0.0);
    // Inflow along the fan axis: the boat's forward airspeed projected on the thrust axis.
    const double inflow = u_air_mps * axis.x();
    const double n = state.fan_speed_rps[i];
    const double thrust = fan_thrust_n(fan, n, inflow);
    const double power = fan_shaft_power_w(fan, n);
    state.thrust_n[i] = thrust;
    state.shaft_power_w += power;
    if (fan.electrical_efficiency > 0.0)
      state.electrical_power_w += power / fan.electrical_efficiency;
    const Eigen::Vector3d force = thrust * axis;
    const Eigen::Vector3d arm = fan.position_m - com_m;
    w.force += force;
    w.torque += arm.cross(force);
    // Shaft reaction torque Q = P / (2 pi n) about the thrust axis (sign: model's spin_direction,
    // reversed when the fan runs backwards).
    if (std::abs(n) > 1e-6) {
      const double q = power / (2.0 * std::numbers::pi * std::abs(n));
      w.torque += static_cast<double>(fan.spin_direction) * std::copysign(q, n) * axis;
    }
  }
  return w;
}

}  // namespace flotilla::physics

// Fan actuators: first-order motor lag, thrust with inflow roll-off, shaft power and reaction
// torque; vectoring angle with rate and angle limits (one rotating fan) or two fixed fans.
#pragma once

#include <array>

#include "engine/model/boat_model.h"
#include "engine/physics/hydrodynamics.h"

namespace flotilla::physics {

// What a controller asks of the actuators. Fan fractions are of n_max in [-1, 1] (negative =
// reverse); for a vectored layout only fan 0 is used.
struct ActuatorCommand {
  std::array<double, 2> fan_fraction{0.0, 0.0};
  double vector_angle_rad = 0.0;
};

struct ActuatorState {
  std::array<double, 2> fan_speed_rps{0.0, 0.0};  // n, signed
  double vector_angle_rad = 0.0;                  // current servo angle (vectored layout)
  std::array<double, 2> thrust_n{0.0, 0.0};       // last computed thrust per fan
  double shaft_power_w = 0.0;                     // last total shaft power
  double electrical_power_w = 0.0;                // shaft power / efficiency, all fans
  // Cache of the motor-lag factors 1 - exp(-dt/tau) for the last dt (dt is fixed in a run).
  double lag_dt_s = -1.0;
  std::array<double, 2> lag_alpha{1.0, 1.0};
};

// Fan thrust (N): C_T rho n|n| D^4 (1 - J/J0), J = u_air / (|n| D), the factor clamped to [0, 1].
double fan_thrust_n(const model::Fan& fan, double n_rps, double inflow_mps);
// Shaft power (W): C_P rho |n|^3 D^5.
double fan_shaft_power_w(const model::Fan& fan, double n_rps);
// Fan speed (rev/s) that gives `thrust_n` with no inflow (feed-forward for controllers).
double fan_speed_for_thrust(const model::Fan& fan, double thrust_n);

// Advances motor lag and servo by dt_s towards `cmd`. `powered` false (empty battery) commands 0.
void advance_actuators(const model::Actuators& a, const ActuatorCommand& cmd, bool powered,
                       double dt_s, ActuatorState& state);

// Thrust wrench about the centre of mass (body frame) for body surge velocity relative to the air
// `u_air_mps`; stores per-fan thrust and power in `state`. `com_m` is the CoM in the body frame.
Wrench actuator_wrench(const model::Actuators& a, const Eigen::Vector3d& com_m, double u_air_mps,
                       ActuatorState& state);

}  // namespace flotilla::physics

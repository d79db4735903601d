# Parameters of the default air-boat that URDF has no tags for (docs/boat-model-format.md).
# Units are in the key names; every key may be left out to get the default shown here.
format_version: 1

hull:                       # point-column buoyancy grid on the hull's bottom plane
  length_m: 1.0
  beam_m: 0.5
  height_m: 0.20            # draft + freeboard of each column
  bottom_z_m: -0.05         # bottom plane, body z
  columns_x: 6
  columns_y: 3

hydrodynamics:
  water_density_kgpm3: 1000.0
  x_u_kgps: 5.0             # linear surge damping
  x_uu_kgpm: 2.5            # quadratic surge damping
  y_v_kgps: 2.0
  z_w_kgps: 170.0
  k_p_nms: 2.0
  m_q_nms: 15.0
  n_r_nms: 1.7
  n_rr_nms2: 17.0
  crossflow_cd: 0.56        # flat bottom (Hoerner)
  crossflow_strips: 20
  added_mass: true
  added_mass_k_x: 0.91      # m / (m + m_A) per axis
  added_mass_k_y: 0.40
  added_mass_k_yaw: 0.37

actuators:
  layout: vectored          # one fan on a servo-rotated base
  max_vector_angle_deg: 40.0
  vector_rate_radps: 2.0
  fans:
    - name: fan
      position_m: [-0.40, 0.0, 0.35]   # thrust point: the fan hub, body frame
      diameter_m: 0.30
      thrust_coeff: 0.10               # C_T
      power_coeff: 0.05                # C_P
      max_speed_rps: 150.0
      motor_tau_s: 0.15
      advance_ratio_zero: 0.7          # J_0
      air_density_kgpm3: 1.225
      spin_direction: 1
      electrical_efficiency: 0.6

wind_drag:
  c_x_kgpm: 0.07
  c_y_kgpm: 0.09
  c_n_kg: 0.01

battery:
  model: distance           # the thesis' model: b -= K d (1 + R) every interval
  capacity_units: 100.0
  units_per_m: 0.05         # K
  interval_s: 1.0           # tau
  noise: 0.1                # R ~ U(-noise, noise)
  low_fraction: 0.3
  critical_fraction: 0.15

control:
  cruise_speed_mps: 1.5
  acceptance_radius_m: 2.0
  guidance: pivot_turns  # or velocity_vector (docs/physics.md, Guidance)
  lookahead_m: 4.0
  los_lookahead_m: 8.0
  heading_kp_per_rad: 2.0
  heading_kd_s: 0.8
  speed_kp_s_per_m: 0.8
  station_radius_m: 3.0
  station_hysteresis_m: 1.5
  avoidance: true
  avoidance_margin_m: 1.0
  avoidance_time_horizon_s: 10.0
  shore_back_off: true  # pinned against a shore: back off with the fan reversed (docs/physics.md)
  contact_brake: true   # about to touch another boat: brake with the fan (docs/physics.md)

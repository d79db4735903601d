# Parameters of the two-fan air-boat (docs/boat-model-format.md). Keys left out keep the defaults;
# the hull, hydrodynamics and wind drag are those of models/airboat.
format_version: 1

hull:
  length_m: 1.0
  beam_m: 0.5
  height_m: 0.20
  bottom_z_m: -0.05
  columns_x: 6
  columns_y: 3

actuators:
  layout: differential      # two fixed fans: left first, then right
  fans:
    - name: left
      position_m: [-0.40, 0.15, 0.32]
      diameter_m: 0.25      # two 0.25 m fans give about the thrust of one 0.30 m fan
      spin_direction: 1
    - name: right
      position_m: [-0.40, -0.15, 0.32]
      diameter_m: 0.25
      spin_direction: -1    # counter-rotating: the reaction torques cancel

battery:
  model: energy             # fan electrical power + hotel load
  capacity_wh: 237.0        # 4S 16 Ah
  hotel_load_w: 5.0
  low_fraction: 0.3
  critical_fraction: 0.15

control:
  heading_kp_per_rad: 1.5
  heading_kd_s: 0.6

# The default scenario of `flotilla run`: three air-boats survey a small lake.
# A ~300 m x 200 m lake with one island and a light current drifting east-north-east. Each boat
# sweeps one sector of the 30 measurement locations around the island (about 350 m of path at
# 1.5 m/s); alpha ends at the recharge dock, bravo at the assembly point, and at 400 s charlie
# stops and drifts with the current. Format: docs/world-format.md.
format: flotilla-scenario/1
name: lake
description: three air-boats survey 30 locations around the island of a small lake

world:
  name: lake
  # Shoreline, counter-clockwise, metres (x east, y north).
  water: [[10, 30], [60, 5], [130, 12], [190, 0], [250, 15], [295, 45], [300, 100], [285, 150],
          [250, 185], [190, 200], [130, 190], [80, 198], [35, 175], [5, 130], [15, 85], [0, 55]]
  islands:
    - name: heron_island
      polygon: [[135, 85], [165, 80], [178, 98], [168, 118], [142, 120], [128, 102]]
  current:
    type: uniform
    velocity_mps: [0.06, 0.03]      # 0.067 m/s towards the east-north-east
  wind:
    velocity_mps: [1.5, -0.5]       # a light breeze towards the south-east
    gust_stddev_mps: 0.3
    gust_time_constant_s: 5
  recharge_stations:
    - {name: dock, position: [25, 55]}
  assembly_points:
    - {name: gather, position: [215, 155]}
  base_station: {name: base, position: [8, 100], radio_range_m: 250}
  areas:
    - name: shallows
      kind: dangerous
      polygon: [[228, 58], [268, 62], [274, 100], [238, 108]]
  # Measurement locations, named L1 .. L30 by their order here.
  locations:
    - [31, 31]    # L1
    - [78, 36]    # L2
    - [116, 32]   # L3
    - [154, 37]   # L4
    - [192, 33]   # L5
    - [239, 38]   # L6
    - [37, 69]    # L7
    - [75, 74]    # L8
    - [113, 70]   # L9
    - [151, 66]   # L10
    - [198, 71]   # L11
    - [36, 102]   # L12
    - [74, 107]   # L13
    - [112, 103]  # L14
    - [199, 108]  # L15
    - [37, 139]   # L16
    - [75, 144]   # L17
    - [113, 140]  # L18
    - [151, 136]  # L19
    - [198, 141]  # L20
    - [236, 137]  # L21
    - [269, 142]  # L22
    - [72, 170]   # L23
    - [119, 175]  # L24
    - [157, 171]  # L25
    - [195, 176]  # L26
    - [233, 172]  # L27
    - [251, 124]  # L28
    - [103, 156]  # L29
    - [61, 117]   # L30

boats:
  - {name: alpha, model: ../models/airboat/airboat.urdf, position: [50, 160], yaw_deg: 20}
  - {name: bravo, model: ../models/airboat/airboat.urdf, position: [60, 55], yaw_deg: 10}
  - {name: charlie, model: ../models/airboat/airboat.urdf, position: [280, 120], yaw_deg: 120}

sim:
  fidelity: full        # 6-DOF hulls on buoyancy columns: the flagship model
  dt_s: 1/240
  seed: 2024
  duration_s: 450
  control_rate_hz: 20
  record_rate_hz: 10

commands:
  - {boat: alpha, path: [L23, L17, L16, L30, L13, L14, L12, L7, L8, L1, dock], speed_mps: 1.5,
     radius_m: 3}
  - {boat: bravo, path: [L9, L2, L3, L10, L4, L5, L6, L11, L15, L28, gather], speed_mps: 1.5,
     radius_m: 3}
  - {boat: charlie, path: [L22, L21, L20, L27, L26, L25, L19, L24, L29, L18], speed_mps: 1.5,
     radius_m: 3}
  - {time_s: 400, boat: charlie, stop: true}

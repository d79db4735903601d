# A bay open to the sea in the south, with a gridded current read from bay_current.csv: inflow
# through the mouth feeding a clockwise gyre, scaled by a slow tide. One boat holds station in
# the gyre, two survey loops around it. Format: docs/world-format.md.
format: flotilla-scenario/1
name: bay
description: station keeping and surveying in a gridded, tidal current field

world:
  name: bay
  water: [[0, 0], [240, 0], [235, 60], [248, 130], [230, 200], [180, 235], [120, 240], [60, 228],
          [15, 190], [5, 120], [12, 60]]
  islands:
    - name: seal_rock
      polygon: [[175, 70], [192, 72], [196, 88], [180, 94], [170, 84]]
  current:
    type: grid
    file: bay_current.csv       # relative to this file
    variation:                  # semi-diurnal tide: 1 + 0.5 sin(2 pi t / 12.42 h + 90 deg)
      amplitude: 0.5
      period_s: 44712
      phase_deg: 90
  wind: {velocity_mps: [-2, 1], gust_stddev_mps: 0.5, gust_time_constant_s: 8}
  recharge_stations:
    - {name: slipway, position: [30, 40]}
  assembly_points:
    - {name: mouth, position: [120, 20]}
  base_station: {name: harbour_office, position: [10, 30], radio_range_m: 300}
  locations:
    - {name: gyre_centre, position: [130, 150]}
    - [80, 100]
    - [80, 200]
    - [180, 200]
    - [215, 130]
    - [130, 60]

boats:
  - {name: holder, model: ../models/airboat/airboat.urdf, position: [120, 30], yaw_deg: 90}
  - {name: loop_a, model: ../models/airboat/airboat.urdf, position: [60, 40], yaw_deg: 60}
  - {name: loop_b, model: ../models/airboat/airboat.urdf, position: [200, 30], yaw_deg: 120}

sim:
  fidelity: full
  seed: 11
  duration_s: 480

commands:
  - {boat: holder, station_keep: gyre_centre, radius_m: 5}
  - {boat: loop_a, path: [L2, L3, L4, L5, L6, L2], speed_mps: 1.4, radius_m: 3}
  - {boat: loop_b, path: [L5, L4, L3, L2, L6, L5], speed_mps: 1.4, radius_m: 3}
  - {time_s: 400, boat: loop_a, goto: slipway, speed_mps: 1.0}
  - {time_s: 400, boat: loop_b, station_keep: mouth, radius_m: 4}

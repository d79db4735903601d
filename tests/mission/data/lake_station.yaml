# Test scenario: connect_station_keep on the lake: boats join one by one and hold station around
# a point; at 240 s the operator moves the station north (a general interrupt).
format: flotilla-scenario/1
include: ../../../worlds/lake.yaml
name: lake_station
boats:
  - {name: alpha, model: ../../../models/airboat/airboat.urdf, position: [40, 60], yaw_deg: 0}
  - {name: bravo, model: ../../../models/airboat/airboat.urdf, position: [40, 70], yaw_deg: 0}
  - {name: charlie, model: ../../../models/airboat/airboat.urdf, position: [40, 80], yaw_deg: 0}
world:
  # A coastal current as in the thesis' experiment (5.4.3); no wind: the station-keeping
  # controller holds against a current, and gusts would only add noise here.
  current: {type: uniform, velocity_mps: [0.12, 0.05]}
  wind: {velocity_mps: [0, 0], gust_stddev_mps: 0}
commands: null
sim: {fidelity: planar, dt_s: 1/40, seed: 3, duration_s: 480}
mission:
  plan: ../../../plans/connect_station_keep.yaml
  join:
    - {boat: alpha, time_s: 0}
    - {boat: bravo, time_s: 20}
    - {boat: charlie, time_s: 40}
  assembly_spacing_m: 20
  station: {point: [90, 60], radius_m: 8, move_to: [80, 140], move_at_s: 240}

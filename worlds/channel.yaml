# Two basins joined by a narrow channel, and a five-boat Cooperative Location Visit (the standard
# plan, thesis Fig. 4.2): three boats start in the west basin and two in the east, and 20
# locations are drawn from the seed, 8 in each basin and 4 in the channel, so boats from both sides
# meet in the channel on crossing and head-on courses (and pass boats whose tour ended there). The test world of the boat-boat collision
# avoidance (docs/physics.md, "Collision avoidance"); worlds/channel_crossing.yaml scripts the
# same boats straight through the channel. Format: docs/world-format.md, docs/mission-format.md.
format: flotilla-scenario/1
name: channel
description: five air-boats visit 20 locations in two basins joined by a 30 m wide channel

world:
  name: channel
  # West basin 110 m x 100 m, the channel 80 m long and 30 m wide (y 35 .. 65), east basin
  # 110 m x 100 m; counter-clockwise, metres. With the missions' 12 m path clearance every path
  # through the channel lies in its middle 6 m, in both directions.
  water: [[0, 0], [110, 0], [110, 35], [190, 35], [190, 0], [300, 0], [300, 100], [190, 100],
          [190, 65], [110, 65], [110, 100], [0, 100]]
  wind:
    velocity_mps: [1.0, 0.5]        # a light breeze across the channel, gusty (seeded)
    gust_stddev_mps: 0.3
    gust_time_constant_s: 5
  recharge_stations:
    - {name: west_dock, position: [10, 50]}
    - {name: east_dock, position: [290, 50]}
  assembly_points:
    - {name: gather, position: [55, 50]}
  areas:
    - {name: west_basin, kind: survey, polygon: [[0, 0], [110, 0], [110, 100], [0, 100]]}
    - {name: east_basin, kind: survey, polygon: [[190, 0], [300, 0], [300, 100], [190, 100]]}
    - {name: narrows, kind: survey, polygon: [[115, 35], [185, 35], [185, 65], [115, 65]]}

boats:
  - {name: alpha, model: ../models/airboat/airboat.urdf, position: [20, 20], yaw_deg: 0}
  - {name: bravo, model: ../models/airboat/airboat.urdf, position: [20, 80], yaw_deg: 0}
  - {name: charlie, model: ../models/airboat/airboat.urdf, position: [60, 50], yaw_deg: 0}
  - {name: delta, model: ../models/airboat/airboat.urdf, position: [280, 20], yaw_deg: 180}
  - {name: echo, model: ../models/airboat/airboat.urdf, position: [280, 80], yaw_deg: 180}

sim:
  fidelity: planar      # `--fidelity full` for the 6-DOF hulls
  seed: 1
  duration_s: 1200      # an upper bound: the run ends when the plan completes

mission:
  plan: ../plans/clv_standard.yaml
  execution: standard
  locations:
    random: 20
    min_spacing_m: 12
    regions: [{area: west_basin, count: 8}, {area: east_basin, count: 8},
              {area: narrows, count: 4}]
  allocation: {bid: total_cost}

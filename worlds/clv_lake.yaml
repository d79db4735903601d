# The default scenario of `flotilla run`: a Cooperative Location Visit mission with interrupts
# (thesis Fig. 5.3) on the lake of lake.yaml. Three air-boats visit 20 locations placed from the
# seed; the current drifts them east-north-east. A manned boat crosses the lake once (a general
# alarm: every boat assembles at "gather" until it has passed), and bravo and charlie start with
# low batteries, so each is pulled out to the nearest dock for a battery swap when it reaches its
# critical level while the others carry on. Format: docs/world-format.md and docs/mission-format.md.
format: flotilla-scenario/1
include: lake.yaml
name: clv_lake
description: three air-boats visit 20 locations with interrupts (one alarm, battery pull-outs)

boats:
  - {name: alpha, model: ../models/airboat/airboat.urdf, position: [50, 160], yaw_deg: 20}
  - {name: bravo, model: ../models/airboat/airboat.urdf, position: [60, 55], yaw_deg: 10,
     battery_fraction: 0.25}
  - {name: charlie, model: ../models/airboat/airboat.urdf, position: [280, 120], yaw_deg: 120,
     battery_fraction: 0.3}

sim:
  duration_s: 1200      # an upper bound: the run ends when the plan completes
  seed: 2024

world:
  locations: null       # not the lake's 30 survey points: the mission's 20 are drawn from the seed
  # A second dock on the east shore: at its critical level (15% = 300 m of range) a boat must
  # still reach a dock from anywhere on the lake.
  recharge_stations:
    - {name: dock, position: [25, 55]}
    - {name: east_dock, position: [282, 95]}

commands: null          # the plan drives the boats, not scripted commands

mission:
  plan: ../plans/clv_interrupts.yaml
  execution: interrupt
  locations: {random: 20, min_spacing_m: 20}
  # Each location to the boat with the lowest path cost once it is inserted (the thesis' wording
  # in 5.3): balanced tours. The default, cost_increase, gives it to the boat whose cost grows
  # least, which on this lake leaves a boat with nearly everything (docs/mission-format.md).
  allocation: {bid: total_cost}
  assembly_point: gather
  operator: {reaction_delay_s: 0}
  incidents:
    general_alarm: {count: 1, duration_s: 40, window_s: [60, 120]}
    battery_pullout: {swap_time_s: 20}    # at the nearest dock

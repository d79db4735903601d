# Benchmark scenario: clv_interrupts with 5 boats and 30 locations on the lake, planar fidelity,
# one general alarm and two battery pull-outs: one run of a thesis-style table (issue 4).
format: flotilla-scenario/1
include: ../../worlds/clv_lake.yaml
name: clv_5x30
boats:
  - {name: alpha, model: ../../models/airboat/airboat.urdf, position: [50, 160], yaw_deg: 20}
  - {name: bravo, model: ../../models/airboat/airboat.urdf, position: [60, 55], yaw_deg: 10,
     battery_fraction: 0.25}
  - {name: charlie, model: ../../models/airboat/airboat.urdf, position: [280, 120], yaw_deg: 120,
     battery_fraction: 0.3}
  - {name: delta, model: ../../models/airboat/airboat.urdf, position: [150, 20], yaw_deg: 90}
  - {name: echo, model: ../../models/airboat/airboat.urdf, position: [160, 180], yaw_deg: -90}
sim: {fidelity: planar, dt_s: 1/40}
mission:
  locations: {random: 30, min_spacing_m: 18}

# Test scenario: the default lake mission (clv_interrupts, which has no arc for a failed path) in
# planar fidelity, with charlie on a hull holed by a shore met faster than 0.5 m/s. The test
# drives charlie into the east shore; the run ends "boat_lost" rather than hanging to its duration.
format: flotilla-scenario/1
include: ../../../worlds/clv_lake.yaml
name: lake_aground
boats:
  - {name: alpha, model: ../../../models/airboat/airboat.urdf, position: [50, 160], yaw_deg: 20}
  - {name: bravo, model: ../../../models/airboat/airboat.urdf, position: [60, 55], yaw_deg: 10,
     battery_fraction: 0.25}
  - {name: charlie, model: models/fragile.urdf, position: [280, 120], yaw_deg: 120,
     battery_fraction: 0.3}
sim: {fidelity: planar, dt_s: 1/40}

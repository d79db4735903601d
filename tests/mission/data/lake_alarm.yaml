# Test scenario: clv_interrupts on the lake with one long general alarm (planar, for speed).
format: flotilla-scenario/1
include: ../../../worlds/lake.yaml
name: lake_alarm
boats:
  - {name: alpha, model: ../../../models/airboat/airboat.urdf, position: [50, 160], yaw_deg: 20}
  - {name: bravo, model: ../../../models/airboat/airboat.urdf, position: [60, 55], yaw_deg: 10}
  - {name: charlie, model: ../../../models/airboat/airboat.urdf, position: [280, 120], yaw_deg: 120}
commands: null
sim: {fidelity: planar, dt_s: 1/40, seed: 11, duration_s: 1500}
mission:
  plan: ../../../plans/clv_interrupts.yaml
  locations: {random: 12, min_spacing_m: 20}
  assembly_point: gather
  incidents:
    general_alarm: {count: 1, duration_s: 200, window_s: [40, 60]}

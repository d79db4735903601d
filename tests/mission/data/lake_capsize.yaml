# Test scenario: the standard lake mission (clv_standard, whose `ran_flat` arc takes a boat whose
# path failed to its `stranded` place) in full fidelity, with charlie on a hull that capsizes at
# 2 degrees of tilt: it capsizes once under way, its proxy answers ProxyPathFailed, and the run
# ends "boat_lost" instead of waiting for charlie's path to its duration.
format: flotilla-scenario/1
include: ../../../worlds/clv_lake_standard.yaml
name: lake_capsize
boats:
  - {name: alpha, model: ../../../models/airboat/airboat.urdf, position: [50, 160], yaw_deg: 20}
  - {name: bravo, model: ../../../models/airboat/airboat.urdf, position: [60, 55], yaw_deg: 10}
  - {name: charlie, model: models/tippy.urdf, position: [280, 120], yaw_deg: 120}
sim: {fidelity: full, dt_s: 1/240}

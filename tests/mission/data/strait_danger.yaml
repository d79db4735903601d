# Test scenario: three boats start west of a reed bed that spans the whole strait and visit
# locations east of it, so all three enter the dangerous area at about the same time.
format: flotilla-scenario/1
name: strait_danger
world:
  name: strait
  water: [[0, 0], [240, 0], [240, 120], [0, 120]]
  current: {type: uniform, velocity_mps: [0.0, 0.04]}
  areas:
    - {name: reeds, kind: dangerous, polygon: [[90, -1], [115, -1], [115, 121], [90, 121]]}
    - {name: far_side, kind: survey, polygon: [[140, 12], [228, 12], [228, 108], [140, 108]]}
boats:
  - {name: alpha, model: ../../../models/airboat/airboat.urdf, position: [20, 30]}
  - {name: bravo, model: ../../../models/airboat/airboat.urdf, position: [20, 60]}
  - {name: charlie, model: ../../../models/airboat/airboat.urdf, position: [20, 90]}
sim: {fidelity: planar, dt_s: 1/40, seed: 5, duration_s: 1200}
mission:
  plan: ../../../plans/clv_dangerous_area.yaml
  locations: {random: 9, min_spacing_m: 18, area: far_side}
  allocation: {bid: total_cost}     # balanced tours: every boat gets locations beyond the reeds
  incidents:
    dangerous_area: {area: reeds, boats_inside: 2}

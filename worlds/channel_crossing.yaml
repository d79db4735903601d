# The channel of channel.yaml without the mission: five boats scripted straight through the
# channel along its centre line, three eastbound and two westbound, timed to meet in the middle of
# it (head-on, and eastbound boats catching up on each other). Run it with `--set
# sim.avoidance=false` to see the boats collide. Format: docs/world-format.md.
format: flotilla-scenario/1
include: channel.yaml
name: channel_crossing
description: three eastbound and two westbound air-boats meet head-on in a 30 m wide channel

world:
  wind: {velocity_mps: [1.0, 0.5], gust_stddev_mps: 0.5}

boats:
  - {name: alpha, model: ../models/airboat/airboat.urdf, position: [60, 70], yaw_deg: -20}
  - {name: bravo, model: ../models/airboat/airboat.urdf, position: [50, 30], yaw_deg: 20}
  - {name: charlie, model: ../models/airboat/airboat.urdf, position: [30, 50], yaw_deg: 0}
  - {name: delta, model: ../models/airboat/airboat.urdf, position: [240, 70], yaw_deg: 200}
  - {name: echo, model: ../models/airboat/airboat.urdf, position: [255, 30], yaw_deg: 160}

sim:
  duration_s: 300
  stop_when_idle: true

mission: null

commands:
  - {boat: alpha, path: [[95, 50], [205, 50], [260, 80]], speed_mps: 1.5, radius_m: 3}
  - {boat: bravo, path: [[95, 50], [205, 50], [260, 20]], speed_mps: 1.5, radius_m: 3}
  - {boat: charlie, path: [[95, 50], [205, 50], [280, 50]], speed_mps: 1.5, radius_m: 3}
  - {boat: delta, path: [[205, 50], [95, 50], [40, 80]], speed_mps: 1.5, radius_m: 3}
  - {boat: echo, path: [[205, 50], [95, 50], [40, 20]], speed_mps: 1.5, radius_m: 3}

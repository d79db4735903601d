# Boat-boat collision avoidance (docs/physics.md, "Collision avoidance") on worlds/channel_crossing.yaml,
# full fidelity: three eastbound and two westbound boats meet in a 30 m channel. Measured on seeds
# 1-30: with avoidance 25 of 30 runs have no contact at all (seeds 14, 16, 22, 25 and 30 have a
# boat-boat contact: eastbound boats converging on their shared waypoints), without it 4 of 30; so
# at least 80% must pass, which fails with `sim.avoidance: false`.
format: flotilla-scenario/1
include: ../../worlds/channel_crossing.yaml
name: channel_crossing_avoidance
sim: {fidelity: full}
expect:
  seeds: 1..30
  at_least: 80%
  no_collisions: [boat, shore]

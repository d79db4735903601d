# The default lake on a gusty day: includes lake.yaml and overrides only the wind, the name and the
# seed (mappings merge key by key; see docs/world-format.md, "Includes and overrides").
format: flotilla-scenario/1
include: lake.yaml
name: lake-windy
description: the default lake survey in a 4 m/s gusty breeze

world:
  wind:
    velocity_mps: [4, 1]
    gust_stddev_mps: 1.2
    gust_time_constant_s: 6

sim:
  seed: 2025

# Test scenario: clv_interrupts on the lake with a general alarm and a battery pull-out (bravo).
format: flotilla-scenario/1
include: lake_pullout.yaml
name: lake_incidents
mission:
  locations: {random: 15, min_spacing_m: 20}
  incidents:
    general_alarm: {count: 1, duration_s: 40, window_s: [60, 90]}

# Test scenario: clv_interrupts on the lake; bravo starts low and is pulled out to recharge.
format: flotilla-scenario/1
include: lake_alarm.yaml
name: lake_pullout
boats:
  - {name: alpha, model: ../../../models/airboat/airboat.urdf, position: [50, 160], yaw_deg: 20}
  - {name: bravo, model: ../../../models/airboat/airboat.urdf, position: [60, 55], yaw_deg: 10,
     battery_fraction: 0.2}
  - {name: charlie, model: ../../../models/airboat/airboat.urdf, position: [280, 120], yaw_deg: 120}
mission:
  locations: {random: 18, min_spacing_m: 20}
  incidents:
    general_alarm: null
    battery_pullout: {swap_time_s: 20, station: dock}

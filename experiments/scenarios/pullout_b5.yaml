# Table 5.1 base, 5 boats: battery-driven pull-outs (the calibrated battery and initial charges below), swap
# time 10 s (set incidents.battery_pullout.swap_time_s to 20 for the other level). No alarms.
format: flotilla-scenario/1
include: lake_b5.yaml
name: pullout_b5
# Initial charge staggered from 100% down to 70% (the same seeds in both conditions): boats with
# identical batteries travelling at the same speed go critical at the same tick, so every pull-out
# would take the whole team at once, where the thesis' pull-out is "a boat with a low battery" while
# "some of the team will remain idle" (727).
boats:
  - {name: alpha, model: ../../models/airboat/airboat.urdf, position: [50, 160], yaw_deg: 20,
     battery_fraction: 1}
  - {name: bravo, model: ../../models/airboat/airboat.urdf, position: [60, 55], yaw_deg: 10,
     battery_fraction: 0.925}
  - {name: charlie, model: ../../models/airboat/airboat.urdf, position: [280, 120], yaw_deg: 120,
     battery_fraction: 0.85}
  - {name: delta, model: ../../models/airboat/airboat.urdf, position: [150, 20], yaw_deg: 90,
     battery_fraction: 0.775}
  - {name: echo, model: ../../models/airboat/airboat.urdf, position: [160, 180], yaw_deg: -90,
     battery_fraction: 0.7}
mission:
  # Calibrated (docs/experiments.md "Calibration"; thesis 703 gives the discharge law but leaves K,
  # the capacity, the critical level and the boats' initial charge open): 1 unit per metre, noise
  # 0.1 (R ~ U(-0.1, 0.1), 703). Reserve: critical at 40% of 375 = 150 units, at least 136 m at
  # +10% noise. The farthest free water is about 90 m by path from its nearest dock, and boats
  # travel up to ~1.5x that on a dock trip (a U-turn at cruise speed, the escape leg off a shore:
  # traces in notes/tables.md), so 136 m covers it (engine/mission/battery_reserve.h checks it at
  # load); the 100 m reserve of before stranded boats 4-14 m short of a dock. Usable range 225 m,
  # tuned on 3-20-10 so that the standard run's mean #rec is about the thesis' 6 (752; spec 2.4's
  # procedure); the other configurations are outcomes.
  battery: {capacity: 375, units_per_m: 1, interval_s: 1, noise: 0.1, low_fraction: 0.5,
            critical_fraction: 0.4}
  incidents:
    battery_pullout: {swap_time_s: 10}

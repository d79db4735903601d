# Table 5.1 of the thesis (section 5.4.2): the CLV plan with battery-driven boat pull-outs, the
# interrupt plan (Fig. 5.3) against the standard plan (Fig. 4.2: abort, recharge, restart with the
# locations left). 8 configurations (boats-locations-recharge time) x 2 conditions x 10 seeds.
# Run: flotilla experiment experiments/table5_1.yaml --jobs 2   (docs/experiments.md)
# The base scenarios (experiments/scenarios/pullout_b*.yaml, calibrated battery) come with the
# mission-layer half of issue 10.
format: flotilla-experiment/1
name: table5_1
description: "Thesis Table 5.1: CLV and boat pull-out (battery-driven), simple strategy."
factors:
  - name: boats
    levels:
      - {name: "3", scenario: scenarios/pullout_b3.yaml}
      - {name: "5", scenario: scenarios/pullout_b5.yaml}
  - name: locations
    levels:
      - {name: "20", set: {mission.locations.random: 20}}
      - {name: "30", set: {mission.locations.random: 30}}
  - name: recharge_time_s
    levels:
      - {name: "10", set: {mission.incidents.battery_pullout.swap_time_s: 10}}
      - {name: "20", set: {mission.incidents.battery_pullout.swap_time_s: 20}}
# The thesis' row order.
configurations: [3-20-10, 5-20-10, 3-20-20, 5-20-20, 3-30-10, 5-30-10, 3-30-20, 5-30-20]
conditions:
  - name: std
    set: {mission.plan: ../plans/clv_standard.yaml, mission.execution: standard}
  - name: int
    set: {mission.plan: ../plans/clv_interrupts.yaml, mission.execution: interrupt}
repetitions: 10
first_seed: 1
# Re-drawing (docs/experiments.md): the thesis reports completed runs; a seed whose runs do not all
# complete is replaced by the next spare seed, and the report says how many were.
spare_seeds: 5
gains:
  - {name: time, metric: completion_time_s, standard: std, interrupt: int}
  - {name: clicks, metric: operator_clicks, standard: std, interrupt: int}
means:
  - {name: std_rec, metric: recharges, condition: std}
  - {name: int_rec, metric: recharges, condition: int}
thesis: {table: "5.1", values: thesis_values.csv}
checks:
  - {kind: within, quantity: clicks, points: 10}
  - {kind: rises_with, quantity: time, factor: recharge_time_s, at_least: 3,
     text: "time gain rises with the recharge time (thesis 756) in at least 3 of 4 pairs"}
  - {kind: not_less, quantity: int_rec, than: std_rec,
     text: "#rec(Int) >= #rec(Std) (thesis 758)"}

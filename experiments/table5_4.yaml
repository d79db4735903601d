# Table 5.4 of the thesis (section 5.4.2): the CLV plan with a fixed number of pull-outs (3 for 20
# locations, 5 for 30), the simple strategy (interrupt against standard, as in Table 5.1) and the
# reassignment strategy (interrupt_reassign against standard_reassign: the others take the
# pulled-out boat's locations, and all are re-auctioned when it is back). 8 configurations x 4
# conditions x 10 seeds. The thesis prints no reassignment time gain (not significant, 816).
# The base scenarios (experiments/scenarios/fixed_pullout_b*.yaml, `battery_pullout.count`) come
# with the mission-layer half of issue 10.
format: flotilla-experiment/1
name: table5_4
description: "Thesis Table 5.4: CLV and boat pull-out, simple against reassignment strategy."
factors:
  - name: boats
    levels:
      - {name: "3", scenario: scenarios/fixed_pullout_b3.yaml}
      - {name: "5", scenario: scenarios/fixed_pullout_b5.yaml}
  - name: locations
    levels:
      - {name: "20", set: {mission.locations.random: 20}}
      - {name: "30", set: {mission.locations.random: 30}}
  - name: recharges
    levels:
      - {name: "3", set: {mission.incidents.battery_pullout.count: 3}}
      - {name: "5", set: {mission.incidents.battery_pullout.count: 5}}
  - name: recharge_time_s
    levels:
      - {name: "10", set: {mission.incidents.battery_pullout.swap_time_s: 10}}
      - {name: "20", set: {mission.incidents.battery_pullout.swap_time_s: 20}}
# The thesis' rows: 3 pull-outs with 20 locations, 5 with 30.
configurations: [3-20-3-10, 5-20-3-10, 3-20-3-20, 5-20-3-20, 3-30-5-10, 5-30-5-10, 3-30-5-20,
                 5-30-5-20]
conditions:
  - name: std
    set: {mission.plan: ../plans/clv_standard.yaml, mission.execution: standard}
  - name: int
    set: {mission.plan: ../plans/clv_interrupts.yaml, mission.execution: interrupt}
  - name: std_reassign
    set: {mission.plan: ../plans/clv_standard.yaml, mission.execution: standard_reassign}
  - name: int_reassign
    set: {mission.plan: ../plans/clv_interrupts_reassign.yaml,
          mission.execution: interrupt_reassign}
repetitions: 10
first_seed: 1
# Re-drawing (docs/experiments.md): the thesis reports completed runs; a seed whose runs do not all
# complete is replaced by the next spare seed, and the report says how many were.
spare_seeds: 3
gains:
  - {name: simple_time, metric: completion_time_s, standard: std, interrupt: int}
  - {name: simple_clicks, metric: operator_clicks, standard: std, interrupt: int}
  - {name: reassign_time, metric: completion_time_s, standard: std_reassign,
     interrupt: int_reassign}
  - {name: reassign_clicks, metric: operator_clicks, standard: std_reassign,
     interrupt: int_reassign}
means:
  - {name: std_pullouts, metric: pullouts_begun, condition: std}
  - {name: int_pullouts, metric: pullouts_begun, condition: int}
thesis: {table: "5.4", values: thesis_values.csv}
checks:
  - {kind: within, quantity: simple_clicks, points: 10}
  - {kind: within, quantity: reassign_clicks, points: 10}
  - {kind: greater, quantity: reassign_clicks, than: simple_clicks,
     text: "reassignment clicks gain > simple clicks gain in every row (thesis 814)"}
  - {kind: not_significant, quantity: reassign_time,
     text: "reassignment time gain not significant (thesis 816)"}

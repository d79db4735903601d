# Table 5.2 of the thesis (section 5.4.2): the CLV plan with general alarms (1 or 3 per run), the
# interrupt plan (general interrupt to Assemble) against the standard plan (abort, assemble, the
# operator ends it, restart with the locations left). 8 configurations x 2 conditions x 10 seeds.
# The thesis prints only the clicks gain: the time difference was not significant (775).
# The base scenarios (experiments/scenarios/alarm_b*.yaml, alarms at seeded points of the plan's
# progress) come with the mission-layer half of issue 10.
format: flotilla-experiment/1
name: table5_2
description: "Thesis Table 5.2: CLV and general alarm."
factors:
  - name: boats
    levels:
      - {name: "3", scenario: scenarios/alarm_b3.yaml}
      - {name: "5", scenario: scenarios/alarm_b5.yaml}
  - name: locations
    levels:
      - {name: "20", set: {mission.locations.random: 20}}
      - {name: "30", set: {mission.locations.random: 30}}
  - name: alarms
    levels:
      - {name: "1", set: {mission.incidents.general_alarm.count: 1}}
      - {name: "3", set: {mission.incidents.general_alarm.count: 3}}
configurations: [3-20-1, 5-20-1, 3-20-3, 5-20-3, 3-30-1, 5-30-1, 3-30-3, 5-30-3]
conditions:
  - name: std
    set: {mission.plan: ../plans/clv_standard.yaml, mission.execution: standard}
  - name: int
    set: {mission.plan: ../plans/clv_interrupts.yaml, mission.execution: interrupt}
repetitions: 10
first_seed: 1
# Re-drawing (docs/experiments.md): the thesis reports completed runs; a seed whose runs do not all
# complete is replaced by the next spare seed, and the report says how many were.
spare_seeds: 3
gains:
  - {name: time, metric: completion_time_s, standard: std, interrupt: int}
  - {name: clicks, metric: operator_clicks, standard: std, interrupt: int}
means:
  - {name: std_alarms, metric: alarms, condition: std}
  - {name: int_alarms, metric: alarms, condition: int}
thesis: {table: "5.2", values: thesis_values.csv}
checks:
  - {kind: within, quantity: clicks, points: 10}
  - {kind: rises_with, quantity: clicks, factor: alarms,
     text: "clicks gain larger with 3 alarms than with 1 (thesis 773)"}
  - {kind: not_significant, quantity: time, at_least: 5,
     text: "time gain not significant in most rows (thesis 775)"}
  - {kind: not_less, quantity: int_alarms, than: std_alarms,
     text: "every alarm happens in the interrupt runs too (as many as in the standard runs)"}

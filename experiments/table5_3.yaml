# Table 5.3 of the thesis (section 5.4.2): the CLV plan with a dangerous area that 2 or 3 boats
# are inside at once; the interrupt plan (Fig. 5.4a/b: one boat at a time inside, the others carry
# on) against the standard plan (abort, traverse one at a time until at most one is left inside,
# restart with the locations left). 8 configurations x 2 conditions x 10 seeds.
# The base scenarios (experiments/scenarios/danger_b*.yaml): a dangerous channel across the lake
# with 5 of the locations inside it.
format: flotilla-experiment/1
name: table5_3
description: "Thesis Table 5.3: CLV and traverse dangerous area."
factors:
  - name: boats
    levels:
      - {name: "3", scenario: scenarios/danger_b3.yaml}
      - {name: "5", scenario: scenarios/danger_b5.yaml}
  - name: locations
    levels:
      - {name: "20", set: {mission.locations.random: 20}}
      - {name: "30", set: {mission.locations.random: 30}}
  - name: boats_inside
    levels:
      - {name: "2", set: {mission.incidents.dangerous_area.boats_inside: 2}}
      - {name: "3", set: {mission.incidents.dangerous_area.boats_inside: 3}}
configurations: [3-20-2, 5-20-2, 3-20-3, 5-20-3, 3-30-2, 5-30-2, 3-30-3, 5-30-3]
conditions:
  - name: std
    set: {mission.plan: ../plans/clv_standard.yaml, mission.execution: standard}
  - name: int
    set: {mission.plan: ../plans/clv_dangerous_area.yaml, mission.execution: interrupt}
repetitions: 10
first_seed: 1
# The thesis keeps "only situations where at least two boats are simultaneously inside" (808) and
# varies how many (806): a seed counts only when, in both conditions, the operator's first (and
# only: dangerous_area.count 1) intervention found exactly the level's number of boats inside.
# Others are re-drawn from the spare seeds (docs/experiments.md); 3 boats all inside at once is
# the rarest case, hence the many spare seeds.
spare_seeds: 25
keep: {metric: first_inside, equals_level_of: boats_inside}
gains:
  - {name: time, metric: completion_time_s, standard: std, interrupt: int}
  - {name: clicks, metric: operator_clicks, standard: std, interrupt: int}
means:
  - {name: std_incidents, metric: danger_incidents, condition: std}
  - {name: int_incidents, metric: danger_incidents, condition: int}
  - {name: std_inside, metric: max_inside, condition: std}
thesis: {table: "5.3", values: thesis_values.csv}
checks:
  - {kind: within, quantity: clicks, points: 10}

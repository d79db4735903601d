# Table 5.3 with the dangerous area as a passage (experiments/scenarios/danger_passage_b*.yaml: a
# 14 m band the tours cross, 1 location inside) instead of table5_3.yaml's 45 m band with 5 of the
# locations inside: how the time gain depends on the area, which the thesis leaves open (810).
# docs/experiments.md, "Table 5.3 and the area". Three boats inside a passage at once is rare,
# hence 150 spare seeds (about 1 minute with -j 2).
format: flotilla-experiment/1
name: table5_3_passage
description: "Thesis Table 5.3 with the dangerous area as a narrow passage (sensitivity)."
factors:
  - name: boats
    levels:
      - {name: "3", scenario: scenarios/danger_passage_b3.yaml}
      - {name: "5", scenario: scenarios/danger_passage_b5.yaml}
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
spare_seeds: 150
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

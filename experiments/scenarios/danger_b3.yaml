# Table 5.3 base, 3 boats: a dangerous channel across the middle of the lake (y 90-135, round the
# island), the kind of area "a manned boat suddenly enters" (thesis 107). The thesis leaves its
# shape and place open (810); a band the boats' tours must cross puts it on their paths, so that
# 2 or 3 of them are inside at once (806). 5 of the random locations lie inside it. The operator
# steps in once a run (count: 1; thesis 806: one incident, the factor is how many boats are inside
# then); set incidents.dangerous_area.boats_inside to 3 for the other level. table5_3.yaml keeps the
# seeds whose first intervention had exactly that many inside (first_inside, thesis 808) and
# re-draws the others. No alarms, no pull-outs (the model's battery).
format: flotilla-scenario/1
include: lake_b3.yaml
name: danger_b3
world:
  areas:
    - name: shallows
      kind: dangerous
      polygon: [[228, 58], [268, 62], [274, 100], [238, 108]]
    - name: channel
      kind: dangerous
      polygon: [[5, 90], [300, 90], [298, 135], [5, 135]]
mission:
  plan: ../../plans/clv_dangerous_area.yaml
  locations: {random: 20, min_spacing_m: 18, regions: [{area: channel, count: 5}]}
  incidents:
    dangerous_area: {area: channel, boats_inside: 2, count: 1}

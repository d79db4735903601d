# Table 5.3's sensitivity to the area (experiments/table5_3_passage.yaml), 3 boats: danger_b3.yaml
# with the dangerous channel narrowed from 45 m to a 14 m passage (y 105-119, across the lake and
# round the island) and 1 of the random locations inside it instead of 5, so that the boats
# traverse the area, as Fig. 5.4's plan is named, rather than work in it. The thesis leaves the
# area's shape and place open (810). Everything else as danger_b3.yaml.
format: flotilla-scenario/1
include: danger_b3.yaml
name: danger_passage_b3
world:
  areas:
    - name: shallows
      kind: dangerous
      polygon: [[228, 58], [268, 62], [274, 100], [238, 108]]
    - name: channel
      kind: dangerous
      polygon: [[5, 105], [300, 105], [300, 119], [5, 119]]
mission:
  locations: {regions: [{area: channel, count: 1}]}

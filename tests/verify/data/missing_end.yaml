# Broken plan variant (test data for tests/verify/broken_plans_test.cc): all_paths_done leads to `finished`, not to
# the end place, and nothing leads to `end`: the goal is unreachable from the initial marking.
flotilla_plan: 1
name: missing_end
description: the end edge is missing
places:
  - name: start
    start: true
    outputs:
      - event: OperatorSelectBoatList
        fields: {prompt: "Select the boats"}
  - name: execute
    suppress: [no_battery_handling]
    outputs:
      - event: ProxyExecutePath
  - name: finished
    suppress: [no_end_path]
  - name: end
    end: true
    suppress: [unreachable]
transitions:
  - name: boats_selected
    inputs: [OperatorSelectsBoatList]
    from: {start: [">= 1 G", all RT]}
    to: {execute: [take all RT, consume 1 G]}
  - name: all_paths_done
    inputs: [{event: ProxyPathCompleted, blocking: true}]
    from: {execute: ">= 1 P"}
    to: {finished: take all P}   # the fault: should be `end`

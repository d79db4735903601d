# Broken plan variant (test data for tests/verify/broken_plans_test.cc): every SignalLow while the boats are out adds
# a generic token to `signal_log`, which nothing ever takes: an unbounded place.
flotilla_plan: 1
name: unbounded_loop
description: a counter that grows on every SignalLow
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
  - name: signal_log    # the fault: tokens pile up here
    suppress: [no_end_path]
  - name: end
    end: true
transitions:
  - name: boats_selected
    inputs: [OperatorSelectsBoatList]
    from: {start: [">= 1 G", all RT]}
    to: {execute: [take all RT, consume 1 G]}
  - name: all_paths_done
    inputs: [{event: ProxyPathCompleted, blocking: true}]
    from: {execute: ">= 1 P"}
    to: {end: take all P}
  - name: log_signal
    inputs: [SignalLow]
    from: {execute: ">= 1 P"}
    to: {execute: take all P, signal_log: add 1 G}

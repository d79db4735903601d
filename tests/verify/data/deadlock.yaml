# Broken plan variant (test data for tests/verify/broken_plans_test.cc): a boat whose path fails goes to `failed`,
# which has no way out and is not an end place: with one boat, a deadlock.
flotilla_plan: 1
name: deadlock
description: a boat whose path fails waits for ever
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
  - name: failed        # the fault: no transition out, not an end place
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
  - name: path_failed
    inputs: [ProxyPathFailed]
    from: {execute: ">= 1 RT"}
    to: {failed: take all RT}

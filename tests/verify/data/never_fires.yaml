# Broken variant of plans/clv_standard.yaml (test data for tests/verify): `recount` needs two
# generic tokens in allocate, where only one ever is, so it can never fire (minimal fails).
flotilla_plan: 1
name: never_fires
description: a transition that can never fire

places:
  - name: start
    start: true
    outputs:
      - event: OperatorSelectBoatList
        fields: {prompt: "Select the boats for the mission"}
  - name: allocate
    outputs:
      - event: AllocationRequest
  - name: execute
    suppress: [no_battery_handling]
    outputs:
      - event: ProxyExecutePath
  - name: end
    end: true

transitions:
  - name: boats_selected
    inputs: [OperatorSelectsBoatList]
    from: {start: [">= 1 G", all RT]}
    to: {allocate: [take all RT, take 1 G]}
  - name: allocated
    inputs: [AllocationResponse]
    from: {allocate: ">= 1 G"}
    to: {execute: [take all P, consume 1 G]}
  - name: recount
    inputs: [AllocationResponse]
    from: {allocate: ">= 2 G"}
    to: {execute: [take all P, consume 2 G]}
  - name: all_paths_done
    inputs: [{event: ProxyPathCompleted, blocking: true}]
    from: {execute: ">= 1 P"}
    to: {end: take all P}

# Broken variant: clv_standard whose `stranded` place is not declared `terminal: true`. The run
# would end there, but the plan does not say so, so the verifier must report it not effective
# (shipped_plans_test.cc, StrandedPlace).
flotilla_plan: 1
name: stranded_undeclared
description: Cooperative Location Visit without interrupts (Fig. 4.2)

variables:
  locations: {type: points}        # written by the operator
  assignment: {type: proxy_paths}  # locations per boat, from the allocation service
  paths: {type: proxy_paths}       # path per boat, from the path planner

places:
  - name: start
    start: true
    outputs:
      - event: OperatorSelectBoatList
        fields: {prompt: "Select the boats for the mission"}
        markup: {relevant_proxy: all, priority: 1}
  - name: create_locations
    outputs:
      - event: OperatorCreateLocations
        fields: {prompt: "Click the locations to visit"}
  - name: allocate
    outputs:
      - event: AllocationRequest
        fields: {locations: $locations}
  - name: plan_paths
    outputs:
      - event: PathRequest
        fields: {assignment: $assignment}
  - name: execute
    # Without interrupts nothing here reacts to a low battery: the operator aborts the plan instead.
    suppress: [no_battery_handling]
    outputs:
      - event: ProxyExecutePath
        fields: {paths: $paths}
        markup: {relevant_proxy: relevant}
  - name: stranded         # out of battery on its path: it waits for a tow
    suppress: [no_end_path]
  - name: end
    end: true

transitions:
  - name: boats_selected
    inputs: [OperatorSelectsBoatList]
    from: {start: [">= 1 G", all RT]}
    to: {create_locations: [take all RT, take 1 G]}
  - name: locations_created
    inputs: [{event: OperatorCreatedLocations, writes: {locations: locations}}]
    from: {create_locations: ">= 1 G"}
    to: {allocate: [take all P, take 1 G]}
  - name: allocated
    inputs: [{event: AllocationResponse, writes: {assignment: assignment}}]
    from: {allocate: ">= 1 G"}
    to: {plan_paths: [take all P, take 1 G]}
  - name: paths_planned
    inputs: [{event: PathResponse, writes: {paths: paths}}]
    from: {plan_paths: ">= 1 G"}
    to: {execute: [take all P, consume 1 G]}
  - name: all_paths_done
    inputs: [{event: ProxyPathCompleted, blocking: true}]
    from: {execute: ">= 1 P"}
    to: {end: take all P}
  - name: ran_flat
    inputs: [ProxyPathFailed]
    from: {execute: ">= 1 RT"}
    to: {stranded: take all RT}

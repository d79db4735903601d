# Broken variant: clv_interrupts_reassign as it shipped before the verifier, with `take 1 G` /
# `consume 1 G` in its allocation round: every round that overlaps another leaves a generic token
# in `allocate`, and they pile up without bound (shipped_plans_test.cc, ReassignBeforeTheFix).
# Cooperative Location Visit with interrupts, reassignment strategy (thesis 5.4.2, Table 5.4): as
# clv_interrupts, but when a boat leaves to recharge, the locations still to visit are reassigned
# to the boats that stay, and when it comes back everything left is reassigned to all boats. The
# allocation service only hands out locations nobody has visited yet. The interrupts follow
# clv_interrupts (see its header for how they compare with Fig. 5.3).
flotilla_plan: 1
name: reassign_take_one_g
description: CLV with interrupts; a recharging boat's locations go to the others (Table 5.4)

variables:
  locations: {type: points}
  assignment: {type: proxy_paths}
  paths: {type: proxy_paths}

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
  - name: execute          # source and destination place of both interrupts
    outputs:
      - event: ProxyExecutePath
        fields: {paths: $paths}
        markup: {relevant_proxy: relevant}
  - name: end
    end: true

  # General interrupt (Fig. 5.2b): armed by a generic token once the boats are selected.
  - name: alarm_ready
  - name: general_interrupt   # the interrupt place
    outputs:
      - event: GeneralInterrupt
        fields: {name: manned_boat}
        markup: {priority: 10}
  - name: assemble            # the sub-mission interrupt place
    submissions: [{plan: ../../../plans/assemble.yaml, mode: dynamic}]

  # Proxy interrupt (Fig. 5.2a): its interrupt place keeps one generic token for the whole run.
  - name: proxy_interrupt
    outputs:
      - event: ProxyInterrupt
        fields: {name: recharge}
        markup: {relevant_proxy: all, priority: 5}
  - name: recharge
    submissions: [{plan: ../../../plans/recharge.yaml, mode: dynamic}]
  # Boats back from recharging, on their way to the reassignment. A place of their own, because
  # `take all P` takes from every input place: from recharge it would also take the boats still
  # recharging there (review D2b).
  - name: rejoin

transitions:
  - name: boats_selected
    inputs: [OperatorSelectsBoatList]
    from: {start: [">= 1 G", all RT]}
    to:
      create_locations: [take all RT, take 1 G]
      alarm_ready: add 1 G
      proxy_interrupt: add 1 G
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
    # Boats away in an interrupt must come back first: the inhibitors keep the plan from ending.
    from: {execute: ">= 1 P", assemble: absent P, recharge: absent P, allocate: absent P,
           plan_paths: absent P, rejoin: absent P}
    to: {end: take all P}

  # General interrupt: the operator's alarm button puts the generic token into the interrupt place;
  # the start transition has no input event and takes every proxy token from the source place.
  - name: alarm
    inputs: [{event: OperatorInterruptReceived, where: {name: manned_boat}}]
    from: {alarm_ready: ">= 1 G"}
    to: {general_interrupt: take 1 G}
  - name: start_general_interrupt
    from: {general_interrupt: ">= 1 G", execute: ">= 1 P"}
    to: {assemble: [take all P, consume 1 G]}
  # The end: the operator's all-clear, no G needed (thesis L672). The same event ends the assemble
  # sub-mission (R5); `>= 1 SMT` waits for it to return the boats (the completion gate, R10).
  - name: end_general_interrupt
    inputs: [{event: EndInterruptReceived, where: {name: manned_boat}}]
    from: {assemble: ">= 1 SMT"}
    to: {execute: take all SMT, alarm_ready: add 1 G}

  # Proxy interrupt: the named boats go to recharge; the boats that stay get the locations left.
  - name: start_proxy_interrupt
    inputs: [{event: ProxyInterruptReceived, where: {name: recharge}}]
    from: {proxy_interrupt: ">= 1 G", execute: ">= 1 RT"}
    to: {recharge: take all RT, allocate: [take all P, add 1 G]}
  - name: end_proxy_interrupt    # back from recharging: only the boats whose recharge is over
    from: {recharge: ">= 1 SMT"}
    to: {rejoin: take all SMT}
  - name: reassign_all           # everything left is shared by the returned and the working boats
    from: {rejoin: ">= 1 P", execute: []}
    to: {allocate: [take all P, add 1 G]}

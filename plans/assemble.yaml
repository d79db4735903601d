# Assemble sub-mission (general interrupt of Fig. 5.3): ask for a safe point per boat around the
# global assembly position, send the boats there, and wait until the operator ends the interrupt.
flotilla_plan: 1
name: assemble
description: Every boat goes to its safe assembly point and waits for the all-clear

variables:
  assembly_paths: {type: proxy_paths}
  safe_point: {type: point, scope: global, initial: [0, 0]}

places:
  - name: start
    start: true
    outputs:
      - event: AssembleLocationRequest
        fields: {center: $safe_point, spacing_m: 10.0}
  - name: go_to_safe_point
    # The alarm is short; a boat low on battery is handled once the plan resumes.
    suppress: [no_battery_handling]
    outputs:
      - event: ProxyExecutePath
        fields: {paths: $assembly_paths}
        markup: {relevant_proxy: relevant, priority: 10}
  - name: end
    end: true

transitions:
  - name: located
    inputs: [{event: AssembleLocationResponse, writes: {paths: assembly_paths}}]
    from: {start: ">= 1 P"}
    to: {go_to_safe_point: take all P}
  - name: all_clear
    inputs: [{event: EndInterruptReceived, where: {name: manned_boat}}]
    from: {go_to_safe_point: ">= 1 P"}
    to: {end: take all P}

# Broken plan variant (test data for tests/verify/broken_plans_test.cc): a recharge interrupt (as in
# plans/clv_interrupts.yaml) whose end transition puts the recharged boats into `lost` instead of
# back into `execute`: the interrupt never returns its tokens.
flotilla_plan: 1
name: interrupt_lost
description: a proxy interrupt that does not give the boats back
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
  - name: proxy_interrupt
    outputs:
      - event: ProxyInterrupt
        fields: {name: recharge}
  - name: recharge
    submissions: [{plan: ../../../plans/recharge.yaml, mode: dynamic}]
  - name: lost          # the fault: should be execute
    suppress: [no_end_path]
  - name: end
    end: true
transitions:
  - name: boats_selected
    inputs: [OperatorSelectsBoatList]
    from: {start: [">= 1 G", all RT]}
    to: {execute: [take all RT, consume 1 G], proxy_interrupt: add 1 G}
  - name: all_paths_done
    inputs: [{event: ProxyPathCompleted, blocking: true}]
    from: {execute: ">= 1 P", recharge: absent P}
    to: {end: take all P}
  - name: start_proxy_interrupt
    inputs: [{event: ProxyInterruptReceived, where: {name: recharge}}]
    from: {proxy_interrupt: ">= 1 G", execute: ">= 1 RT"}
    to: {recharge: take all RT}
  - name: end_proxy_interrupt
    from: {recharge: ">= 1 SMT"}
    to: {lost: take all SMT}

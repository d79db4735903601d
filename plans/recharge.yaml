# Recharge sub-mission (proxy interrupt of Fig. 5.3): the interrupted boats go to the recharge
# station, wait for the battery swap, and return their tokens to the parent plan once every boat of
# the sub-mission has had its swap (a boat interrupted while another is at the dock may join the
# same sub-mission; the mission layer keeps each boat at the dock until its own swap is done,
# docs/mission-format.md). A boat that runs
# flat on the way (ProxyPathFailed) is stranded: its token stays in `stranded` and the run ends
# there ("stranded" end reason, docs/mission-format.md).
flotilla_plan: 1
name: recharge
description: Go to the recharge station and swap the battery

variables:
  recharge_station: {type: point, scope: global, initial: [0, 0]}
  battery_swap_s: {type: double, scope: global, initial: 20.0}

places:
  - name: start
    start: true
    # These boats are already on their way to recharge.
    suppress: [no_battery_handling]
    outputs:
      - event: ProxyGotoPoint
        fields: {point: $recharge_station}
        markup: {relevant_proxy: relevant}
  - name: swap_battery
    outputs:
      - event: StartTimer
        fields: {duration_s: $battery_swap_s, name: battery_swap}
  - name: swapped          # battery swapped: waits for the others of this sub-mission
  - name: stranded         # out of battery before the dock: it waits for a tow
    terminal: true         # a failure end: the run stops here (docs/plan-verification.md)
  - name: end
    end: true

transitions:
  - name: at_station           # each boat on its own: a boat at the dock does not wait for another
    inputs: [ProxyPathCompleted]  # (it would wait on its reserve, holding station there)
    from: {start: all RT}
    to: {swap_battery: take all RT}
  - name: swap_done
    inputs: [TimerExpired]
    from: {swap_battery: ">= 1 P"}
    to: {swapped: take all P}
  - name: all_swapped          # a boat sent here later, still on its way, is not left behind
    from: {swapped: ">= 1 P", start: absent P, swap_battery: absent P}
    to: {end: take all P}
  - name: ran_flat
    inputs: [ProxyPathFailed]
    from: {start: ">= 1 RT"}
    to: {stranded: take all RT}

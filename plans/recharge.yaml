# Recharge sub-mission (proxy interrupt of Fig. 5.3): the interrupted boats go to the recharge
# station, wait for the battery swap, and return their tokens to the parent plan.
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
  - name: end
    end: true

transitions:
  - name: at_station
    inputs: [{event: ProxyPathCompleted, blocking: true}]
    from: {start: ">= 1 P"}
    to: {swap_battery: take all P}
  - name: swapped
    inputs: [TimerExpired]
    from: {swap_battery: ">= 1 P"}
    to: {end: take all P}

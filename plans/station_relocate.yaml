# Station relocation sub-mission (general interrupt of connect_station_keep): every boat gets its
# own point around the new station point, goes there, and returns its token to the parent plan,
# which holds station again at the end of each boat's path.
flotilla_plan: 1
name: station_relocate
description: Every boat moves to its own point around the new station point

variables:
  station_point: {type: point, scope: global, initial: [0, 0]}
  assembly_spacing_m: {type: double, scope: global, initial: 12.0}
  relocate_paths: {type: proxy_paths}

places:
  - name: start
    start: true
    outputs:
      - event: AssembleLocationRequest
        fields: {center: $station_point, spacing_m: $assembly_spacing_m}
  - name: move
    suppress: [no_battery_handling]   # a short move; the parent holds station afterwards
    outputs:
      - event: ProxyExecutePath
        fields: {paths: $relocate_paths}
        markup: {relevant_proxy: relevant, priority: 10}
  - name: end
    end: true

transitions:
  - name: located
    inputs: [{event: AssembleLocationResponse, writes: {paths: relocate_paths}}]
    from: {start: ">= 1 P"}
    to: {move: take all P}
  - name: arrived
    inputs: [{event: ProxyPathCompleted, blocking: true}]
    from: {move: ">= 1 P"}
    to: {end: take all P}

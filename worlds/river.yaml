# A 400 m reach of a 40 m wide river with a parabolic channel current (0.6 m/s on the centre
# line, flowing east). A ferry boat crosses back and forth, a survey boat works its way upstream
# along the calmer north bank, and a third boat drifts downstream and then holds station below
# the bridge pier. Format: docs/world-format.md.
format: flotilla-scenario/1
name: river
description: crossing and going upstream in a 0.6 m/s channel current

world:
  name: river
  # Banks at about y = -20 and y = +20; the ends (x = 0, x = 400) are open water in reality and
  # walls here.
  water: [[0, -20], [80, -21], [160, -19.5], [240, -21], [320, -20], [400, -20.5],
          [400, 20.5], [320, 21], [240, 19.5], [160, 20.5], [80, 19.5], [0, 20]]
  obstacles:
    - name: bridge_pier
      polygon: [[198, -2], [202, -2], [202, 2], [198, 2]]
  current:
    type: river
    from: [0, 0]            # flow direction: from -> to (east)
    to: [400, 0]
    half_width_m: 20
    max_speed_mps: 0.6
  recharge_stations:
    - {name: jetty, position: [40, 16]}
  assembly_points:
    - {name: eddy, position: [230, 12]}
  base_station: {name: bankhouse, position: [100, 24], radio_range_m: 300}
  areas:
    - name: pier_wake
      kind: dangerous
      polygon: [[202, -6], [240, -6], [240, 6], [202, 6]]
  locations:
    - {name: west_gauge, position: [60, 0]}
    - {name: mid_gauge, position: [180, 0]}
    - {name: east_gauge, position: [340, 0]}

boats:
  - {name: ferry, model: ../models/airboat/airboat.urdf, position: [100, -16], yaw_deg: 90}
  - {name: surveyor, model: ../models/airboat/airboat.urdf, position: [370, 12], yaw_deg: 180}
  - {name: drifter, model: ../models/airboat/airboat.urdf, position: [50, -5]}

sim:
  fidelity: planar        # x, y, yaw: fast, for a long reach
  dt_s: 1/40
  seed: 7
  duration_s: 400
  control_rate_hz: 20
  record_rate_hz: 10

# The surveyor holds station at the end of its survey, 11 m upstream of the ferry berthed at the
# jetty: without `hold` it would drift down onto the ferry (it did, to 1 m, at about 350 s).
commands:
  - {boat: ferry, path: [[100, 12], [100, -12], [100, 12], [100, -12]], speed_mps: 1.5, radius_m: 3}
  - {boat: surveyor, path: [[300, 12], east_gauge, [260, 12], mid_gauge, [120, 12], west_gauge,
                            [30, 12]], speed_mps: 1.6, radius_m: 3, hold: true}
  - {boat: drifter, stop: true}
  - {time_s: 120, boat: drifter, station_keep: [160, -8], radius_m: 4}
  - {time_s: 130, boat: ferry, station_keep: jetty, radius_m: 3}

#!/usr/bin/env python3
# Writes small.trace: the fixed, hand-made trace of the render tests (two boats on a 120 m x 70 m
# pond for 20 s, with every kind of mission record). Run once; the output is checked in.
import json, math

fields = ["x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad", "vx_mps", "vy_mps", "vz_mps",
          "p_radps", "q_radps", "r_radps", "speed_mps", "thrust0_n", "thrust1_n", "fan0_rps",
          "fan1_rps", "vector_angle_rad", "battery_level", "battery_fraction", "mode"]
world = {
    "name": "pond",
    "water": [[0, 0], [120, 0], [120, 70], [60, 76], [0, 70]],
    "islands": [{"name": "rock", "polygon": [[70, 30], [84, 28], [88, 40], [74, 44]]}],
    "obstacles": [{"name": "pier", "polygon": [[5, 60], [20, 60], [20, 63], [5, 63]]}],
    "current": {"type": "vortex", "centre_m": [40.0, 35.0], "core_radius_m": 12.0,
                "max_speed_mps": 0.4},
    "wind": {"mean_velocity_mps": [1.0, 0.0], "gust_stddev_mps": 0.0, "gust_time_constant_s": 5.0},
    "recharge_stations": [{"name": "dock", "position": [10.0, 10.0]}],
    "assembly_points": [{"name": "gather", "position": [110.0, 60.0]}],
    "locations": [{"name": "L1", "position": [30.0, 20.0]}, {"name": "L2", "position": [60.0, 15.0]},
                  {"name": "L3", "position": [95.0, 20.0]}, {"name": "L4", "position": [50.0, 55.0]}],
    "areas": [{"name": "shallows", "kind": "dangerous",
               "polygon": [[95, 40], [115, 40], [115, 55], [95, 55]]}],
    "base_station": {"name": "base", "position": [2.0, 35.0], "radio_range_m": 60.0},
}
header = {"type": "header", "format": "flotilla-trace", "version": 1,
          "scenario": {"name": "pond", "path": "tests/render/data/small.trace"}, "seed": 1,
          "fidelity": "full", "dt_s": 0.1, "record_rate_hz": 1.0, "duration_s": 20.0,
          "sample_fields": fields,
          "boats": [{"name": "red", "model": "airboat", "model_path": "models/airboat/airboat.urdf"},
                    {"name": "blue", "model": "airboat",
                     "model_path": "models/airboat/airboat.urdf"}],
          "world": world}

def boat(t, i):
    if i == 0:  # along a line, rolling and pitching
        x, y, yaw = 20 + 3.0 * t, 20 + 0.5 * t, math.atan2(0.5, 3.0)
        roll, pitch = 0.25 * math.sin(t), 0.1 * math.cos(t)
        mode, speed = 2, 3.04
    else:  # a circle around the vortex
        a = 0.2 * t
        x, y, yaw = 40 + 15 * math.cos(a), 35 + 15 * math.sin(a), a + math.pi / 2
        roll, pitch, mode, speed = 0.0, 0.0, 1, 3.0
    battery = 100 - (2.0 if i == 0 else 4.0) * t
    return [x, y, 0.03, roll, pitch, yaw, 0, 0, 0, 0, 0, 0, speed, 5, 5, 40, 40, 0, battery,
            battery / 100, mode]

lines = [header]
def mission(t, kind, **kw):
    lines.append(dict(type="mission", tick=int(round(t * 10)), t=float(t), kind=kind, **kw))

for k in range(21):
    t = float(k)
    if k == 0:
        mission(0, "locations", value=4)
        mission(0, "boat_state", boat="red", detail="idle")
    if k == 2:
        mission(2, "operator_action", detail="start_plan:survey", value=3)
        mission(2, "plan_status", detail="survey", value=0)
        mission(2, "plan_marking", places=[["survey/start", 0], ["survey/visiting", 2]])
        mission(2, "boat_state", boat="red", detail="visiting")
        mission(2, "spn", detail="{\"fired\":\"go\"}")
    if k == 4:
        mission(4, "location_visited", boat="red", detail="L1", value=0)
    if k == 6:
        mission(6, "incident_begin", boat="blue", detail="battery_pullout", value=1)
        mission(6, "operator_action", boat="blue", detail="trigger_interrupt:recharge", value=2)
        mission(6, "boat_state", boat="blue", detail="recharging")
        mission(6, "future_kind", detail="readers ignore kinds they do not know")
    if k == 8:
        mission(8, "plan_marking", places=[["survey/visiting", 1], ["survey/recharge", 1]])
    if k == 12:
        mission(12, "location_visited", boat="blue", detail="L4", value=3)
    if k == 14:
        mission(14, "incident_end", boat="blue", detail="battery_pullout", value=1)
    lines.append({"type": "sample", "tick": k * 10, "t": t, "boats": [boat(t, 0), boat(t, 1)]})
lines.append({"type": "end", "tick": 200, "t": 20.0, "reason": "duration"})
with open("small.trace", "w") as f:
    for l in lines:
        f.write(json.dumps(l, separators=(",", ":")) + "\n")

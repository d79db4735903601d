#!/usr/bin/env python3
"""Boat-boat and shore contacts of a scenario over many seeds, avoidance on and off (issue 14,
docs/physics.md "Collision avoidance").

  experiments/scenarios/measure_contacts.py BIN SCENARIO [--seeds 30] [--fidelity planar]
      [--jobs 1] [--avoidance on,off]

e.g. experiments/scenarios/measure_contacts.py build/ci/bin/flotilla worlds/channel.yaml
Each run is `BIN run SCENARIO --seed S --fidelity F --set sim.avoidance=X --summary ... --csv ...`
(in a temporary folder). Prints, per avoidance setting, a line of totals (runs with a boat-boat
contact, boat-boat and shore contacts, plans completed, the closest approach of two boat centres
in the 10 Hz CSV) and the seeds with contacts.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path


def run_one(binary, scenario, seed, fidelity, avoidance, folder):
    stem = Path(folder) / f"{avoidance}-{seed}"
    summary, trace_csv = f"{stem}.json", f"{stem}.csv"
    cmd = [binary, "run", scenario, "--seed", str(seed), "--fidelity", fidelity, "-q",
           "--set", f"sim.avoidance={'true' if avoidance == 'on' else 'false'}",
           "--summary", summary, "--csv", trace_csv]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    with open(summary) as f:
        s = json.load(f)
    events = s.get("events", {})
    # Closest approach of two boats' centres at the CSV's samples.
    closest = math.inf
    by_time = {}
    with open(trace_csv) as f:
        for row in csv.DictReader(f):
            by_time.setdefault(row["time_s"], []).append((float(row["x_m"]), float(row["y_m"])))
    for pts in by_time.values():
        for i in range(len(pts)):
            for j in range(i + 1, len(pts)):
                closest = min(closest, math.dist(pts[i], pts[j]))
    mission = s.get("mission", {})
    return {
        "seed": seed,
        "boat": events.get("CollisionBoat", 0),
        "shore": events.get("CollisionShore", 0),
        "completed": mission.get("plan_completed", s.get("end_reason") != "duration"),
        "end_reason": s.get("end_reason", "?"),
        "closest_m": closest,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("binary")
    ap.add_argument("scenario")
    ap.add_argument("--seeds", type=int, default=30)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--fidelity", default="planar")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--avoidance", default="on,off")
    a = ap.parse_args()
    seeds = range(a.first_seed, a.first_seed + a.seeds)
    with tempfile.TemporaryDirectory() as folder:
        for avoidance in a.avoidance.split(","):
            with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
                rows = list(pool.map(
                    lambda s: run_one(a.binary, a.scenario, s, a.fidelity, avoidance, folder),
                    seeds))
            hit = [r for r in rows if r["boat"] > 0]
            print(f"{a.scenario} {a.fidelity} avoidance {avoidance}: {len(rows)} seeds, "
                  f"{len(hit)} with boat-boat contact, boat-boat contacts "
                  f"{sum(r['boat'] for r in rows)}, shore contacts {sum(r['shore'] for r in rows)} "
                  f"(in {sum(1 for r in rows if r['shore'] > 0)} runs), completed "
                  f"{sum(1 for r in rows if r['completed'])}, closest approach "
                  f"{min(r['closest_m'] for r in rows):.2f} m")
            for r in rows:
                if r["boat"] or r["shore"] or not r["completed"]:
                    print(f"  seed {r['seed']}: boat {r['boat']}, shore {r['shore']}, "
                          f"closest {r['closest_m']:.2f} m, end {r['end_reason']}")
            sys.stdout.flush()


if __name__ == "__main__":
    main()

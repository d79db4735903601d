#!/usr/bin/env python3
"""How the boats move in a scenario over many seeds (issue 14's figures).

Runs `flotilla run [SCENARIO] --seed S --fidelity F -q --summary ... [--set K=V ...]` for each seed
and fidelity and prints, per fidelity: how many runs completed (the plan completed, or without a
mission every path ended) and their median time, the per-boat distance travelled over the planned
paths' length (path_x) and the turning done over the heading changes the paths require (turn_x)
as median / 90th percentile / worst over every boat of every run, the boat-boat and shore
contacts (events, and the runs that had any) and the shore back-offs; with --closest also the
closest approach of two boat centres at the 10 Hz CSV's samples. Standard library only.

  scripts/motion_figures.py --flotilla build/release/bin/flotilla --seeds 1-30
  scripts/motion_figures.py worlds/channel.yaml --fidelity full --set sim.avoidance=false
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor


def seed_list(text):
    seeds = []
    for part in text.split(","):
        if "-" in part:
            lo, hi = part.split("-", 1)
            seeds.extend(range(int(lo), int(hi) + 1))
        else:
            seeds.append(int(part))
    return seeds


def closest_approach(csv_path):
    """The smallest distance between two boats' centres at any sample of a `--csv` file."""
    by_time = {}
    with open(csv_path, encoding="utf-8") as f:
        for row in csv.DictReader(f):
            by_time.setdefault(row["time_s"], []).append((float(row["x_m"]), float(row["y_m"])))
    closest = math.inf
    for pts in by_time.values():
        for i in range(len(pts)):
            for j in range(i + 1, len(pts)):
                closest = min(closest, math.dist(pts[i], pts[j]))
    return closest


def run_one(args, seed, fidelity, folder):
    stem = os.path.join(folder, f"{fidelity}_{seed}")
    cmd = [args.flotilla, "run", "--seed", str(seed), "--fidelity", fidelity, "-q",
           "--summary", stem + ".json"]
    if args.scenario:
        cmd.insert(2, args.scenario)
    for setting in args.set:
        cmd += ["--set", setting]
    if args.closest:
        cmd += ["--csv", stem + ".csv"]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if proc.returncode != 0 and not os.path.exists(stem + ".json"):
        sys.exit(f"motion_figures: {' '.join(cmd)} failed ({proc.returncode}):\n{proc.stderr}")
    with open(stem + ".json", encoding="utf-8") as f:
        summary = json.load(f)
    summary["closest_m"] = closest_approach(stem + ".csv") if args.closest else None
    return seed, summary


def completed(summary):
    if "mission" in summary:
        return summary["end_reason"] == "plan_completed"
    return summary["end_reason"] == "idle"  # every scripted path ended


def percentile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def report(fidelity, results):
    done = [s for _, s in results if completed(s)]
    median_time = f", median {statistics.median(s['sim_time_s'] for s in done):.0f} s" if done else ""
    print(f"{fidelity}: completed in {len(done)}/{len(results)} runs{median_time}")
    path_x, turn_x = [], []
    capsized = 0
    for _, s in results:
        for b in s["boats"]:
            if b["path_planned_m"] > 0.0:
                path_x.append(b["path_distance_ratio"])
            if b["turning_required_rad"] > 0.0:
                turn_x.append(b["turning_ratio"])
            capsized += 1 if b["capsized"] else 0
    for name, values in (("path_x", path_x), ("turn_x", turn_x)):
        if values:
            print(f"  {name}: median {statistics.median(values):.2f}, "
                  f"p90 {percentile(values, 0.9):.2f}, worst {max(values):.2f} "
                  f"over {len(values)} boat-runs")
    # One CollisionBoat event per contact between two boats, one CollisionShore per shore contact.
    boat = {seed: s["events"].get("CollisionBoat", 0) for seed, s in results}
    shore = {seed: s["events"].get("CollisionShore", 0) for seed, s in results}
    print(f"  contacts: boat-boat {sum(boat.values())} "
          f"(runs {sorted(k for k, n in boat.items() if n)}), "
          f"shore {sum(shore.values())} ({sum(1 for n in shore.values() if n)} runs); "
          f"capsized boats {capsized}")
    back_offs = {seed: s["events"].get("ShoreBackOff", 0) for seed, s in results}
    print(f"  shore back-offs: {sum(back_offs.values())} "
          f"(runs {sorted(k for k, n in back_offs.items() if n)})")
    closest = [s["closest_m"] for _, s in results if s["closest_m"] is not None]
    if closest:
        print(f"  closest approach of two boat centres: {min(closest):.2f} m")
    for reason in sorted({s["end_reason"] for _, s in results if not completed(s)}):
        seeds = [seed for seed, s in results if s["end_reason"] == reason and not completed(s)]
        print(f"  ended '{reason}': seeds {seeds}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n", maxsplit=1)[0])
    parser.add_argument("scenario", nargs="?", default="",
                        help="scenario file (default: flotilla run's built-in mission)")
    parser.add_argument("--flotilla", default="build/release/bin/flotilla")
    parser.add_argument("--seeds", default="1-30", help="e.g. 1-30 or 2024 or 1,5,9")
    parser.add_argument("--fidelity", default="planar,full")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="passed on to flotilla run (repeatable), e.g. sim.avoidance=false")
    parser.add_argument("--closest", action="store_true",
                        help="also the closest approach of two boats (writes each run's --csv)")
    parser.add_argument("-j", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    seeds = seed_list(args.seeds)
    with tempfile.TemporaryDirectory() as folder, ThreadPoolExecutor(args.j) as pool:
        for fidelity in args.fidelity.split(","):
            jobs = [pool.submit(run_one, args, s, fidelity, folder) for s in seeds]
            report(fidelity, [j.result() for j in jobs])


if __name__ == "__main__":
    main()

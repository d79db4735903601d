#!/usr/bin/env python3
"""How the boats move on a mission over many seeds (issue 14's figures).

Runs `flotilla run SCENARIO --seed S --fidelity F -q --summary ...` for each seed and fidelity and
prints, per fidelity: how many runs ended with the mission complete, the per-boat distance
travelled over the planned paths' length (path_x) and the turning done over the heading changes
the paths require (turn_x) as median / 90th percentile / worst over every boat of every run, and
the boat-boat and shore contacts. Standard library only.

  scripts/motion_figures.py --flotilla build/release/bin/flotilla --seeds 1-30
"""
import argparse
import json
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


def run_one(flotilla, scenario, seed, fidelity, folder):
    out = os.path.join(folder, f"{fidelity}_{seed}.json")
    cmd = [flotilla, "run", "--seed", str(seed), "--fidelity", fidelity, "-q", "--summary", out]
    if scenario:
        cmd.insert(2, scenario)
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        sys.exit(f"motion_figures: {' '.join(cmd)} failed ({proc.returncode}):\n{proc.stderr}")
    with open(out, encoding="utf-8") as f:
        return seed, json.load(f)


def percentile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def report(fidelity, results):
    complete = sum(1 for _, s in results if s["end_reason"] == "plan_completed")
    path_x, turn_x = [], []
    boat_contacts = shore_contacts = capsized = 0
    for _, s in results:
        for b in s["boats"]:
            if b["path_planned_m"] > 0.0:
                path_x.append(b["path_distance_ratio"])
            if b["turning_required_rad"] > 0.0:
                turn_x.append(b["turning_ratio"])
            capsized += 1 if b["capsized"] else 0
        boat_contacts += s["events"].get("CollisionBoat", 0)
        shore_contacts += s["events"].get("CollisionShore", 0)
    times = [s["sim_time_s"] for _, s in results if s["end_reason"] == "plan_completed"]
    median_time = f", median {statistics.median(times):.0f} s" if times else ""
    print(f"{fidelity}: plan completed in {complete}/{len(results)} runs{median_time}")
    for name, values in (("path_x", path_x), ("turn_x", turn_x)):
        if values:
            print(f"  {name}: median {statistics.median(values):.2f}, "
                  f"p90 {percentile(values, 0.9):.2f}, worst {max(values):.2f} "
                  f"over {len(values)} boat-runs")
    # A boat-boat contact is one event on each boat.
    print(f"  contacts: boat-boat {boat_contacts // 2}, shore {shore_contacts}; "
          f"capsized boats {capsized}")
    others = sorted({s["end_reason"] for _, s in results} - {"plan_completed"})
    for reason in others:
        seeds = [seed for seed, s in results if s["end_reason"] == reason]
        print(f"  ended '{reason}': seeds {seeds}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scenario", nargs="?", default="",
                        help="scenario file (default: flotilla run's built-in mission)")
    parser.add_argument("--flotilla", default="build/release/bin/flotilla")
    parser.add_argument("--seeds", default="1-30", help="e.g. 1-30 or 2024 or 1,5,9")
    parser.add_argument("--fidelity", default="planar,full")
    parser.add_argument("-j", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    seeds = seed_list(args.seeds)
    with tempfile.TemporaryDirectory() as folder, ThreadPoolExecutor(args.j) as pool:
        for fidelity in args.fidelity.split(","):
            jobs = [pool.submit(run_one, args.flotilla, args.scenario, s, fidelity, folder)
                    for s in seeds]
            report(fidelity, [j.result() for j in jobs])


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The motion table of docs/rcrs.md from the runs.csv of scenarios/sweeps/rcrs_centre_motion.yaml.

    python3 studies/rcrs_motion_table.py SWEEP_DIR

Per strategy, over the seeds: motion runs completed, contacts (robot-robot, robot-obstacle, robot-wall,
summed over the runs), faults, the smallest clearance, the completion in grid steps at each level
(the motion level's completion_seconds / seconds_per_step) and the paired ratio motion / grid.
"""
import csv
import statistics
import sys
from collections import defaultdict


def main():
    runs = defaultdict(dict)  # strategy -> level -> seed -> row
    with open(f"{sys.argv[1]}/runs.csv", newline="") as f:
        for r in csv.DictReader(f):
            runs[r["strategy"]].setdefault(r["level"], {})[r["seed"]] = r
    print("| strategy | motion runs completed | contacts (robot, obstacle, wall) | faults | min clearance (m) | "
          "grid steps, grid | grid steps, motion | motion / grid (paired) |")
    print("|---|---|---|---|---|---|---|---|")
    for strategy, levels in runs.items():
        motion, grid = levels["motion"], levels["grid"]
        done = [r for r in motion.values() if r["completed"] == "true"]
        contacts = [sum(int(r[f"collisions.{k}"]) for r in motion.values())
                    for k in ("robot_robot", "robot_obstacle", "robot_wall")]
        faults = sum(int(r["faults"]) for r in motion.values())
        clearance = min(float(r["min_clearance"]) for r in motion.values())
        g = statistics.mean(float(r["completion_time"]) for r in grid.values() if r["completed"] == "true")
        m = statistics.mean(float(r["completion_time"]) for r in done)
        ratio = statistics.mean(float(motion[s]["completion_time"]) / float(grid[s]["completion_time"])
                                for s in motion if motion[s]["completed"] == "true" and grid[s]["completed"] == "true")
        print(f"| {strategy} | {len(done)}/{len(motion)} | {contacts[0]}, {contacts[1]}, {contacts[2]} | {faults} | "
              f"{clearance:.3f} | {g:.0f} | {m:.0f} | {ratio:.3f} |")


if __name__ == "__main__":
    main()

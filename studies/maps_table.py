#!/usr/bin/env python3
"""The results table of docs/maps.md from the imported maps' sweeps (scenarios/sweeps/maps_*.yaml).

    python3 studies/maps_table.py MAP=SWEEP_DIR [MAP=SWEEP_DIR ...] [--csv FILE]

One row per map, level and strategy, from the sweep's table.csv (95% intervals with the t quantile, as
gather computes them): runs completed, completion in grid steps, completion / lower bound, the paired
ratio to gebea at the same level, largest_network_share, the cells explored twice; for the motion level,
from runs.csv, the contacts summed over the runs and the least clearance of any. Prints the table, and
keeps it as FILE (bench/results/<machine>/maps.csv, which the docs show).
"""
import sys

from results import csv_option, rows, show


def pm(r, key, digits):
    return f"{float(r[key + '_mean']):.{digits}f} ± {float(r[key + '_ci95']):.{digits}f}"


def main():
    args = sys.argv[1:]
    (csv_file,) = csv_option(args)
    table = []
    for arg in args:
        name, sweep = arg.split("=", 1)
        motion = {}  # strategy -> (contacts, least clearance)
        for r in rows(f"{sweep}/runs.csv"):
            if r["level"] != "motion":
                continue
            contacts = sum(int(r[f"collisions.{k}"]) for k in ("robot_robot", "robot_obstacle", "robot_wall"))
            was = motion.get(r["strategy"], (0, float("inf")))
            motion[r["strategy"]] = (was[0] + contacts, min(was[1], float(r["min_clearance"])))
        for r in rows(f"{sweep}/table.csv"):
            ratio = pm(r, "completion_ratio_to_gebea", 2) if r["completion_ratio_to_gebea_mean"] else "1"
            contacts, clearance = motion.get(r["strategy"], ("-", None)) if r["level"] == "motion" else ("-", None)
            table.append([name, r["level"], r["strategy"], f"{r['completed']}/{r['runs']}",
                          pm(r, "completion_time", 0), pm(r, "completion_over_lower_bound", 2), ratio,
                          f"{float(r['largest_network_share_mean']):.3f}", f"{float(r['overlap_cells_mean']):.0f}",
                          contacts, "-" if clearance is None else f"{clearance * 1000:.1f}"])
    show(["map", "level", "strategy", "runs", "completion (steps)", "/ lower bound", "/ gebea (paired)",
          "largest_network_share", "overlap_cells", "contacts", "least clearance (mm)"], table, csv_file)


if __name__ == "__main__":
    main()

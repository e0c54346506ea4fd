#!/usr/bin/env python3
"""The results table of docs/rcrs.md from Sakae's sweeps (scenarios/sweeps/rcrs_sakae*.yaml).

    python3 studies/rcrs_table.py START=SWEEP_DIR [START=SWEEP_DIR ...] [--csv FILE]

One row per start, allocation and strategy. From the sweep's table.csv (95% intervals with the t
quantile, as gather computes them): completion in grid steps, completion / lower bound, the paired
ratio to gebea, connected_fraction, largest_network_share, the cells explored twice. From runs.csv
and each run's coverage.csv: the step by which every cell was explored (completion also waits for the
last task), the tasks solved and the mean task latency (steps from a task's discovery to its solution).
Prints the table, and keeps it as FILE (bench/results/<machine>/rcrs_sakae.csv, which the docs show).
"""
import csv
import sys
from collections import defaultdict

from results import csv_option, rows, show


def explored_at(sweep, job):
    with open(f"{sweep}/runs/{job}/coverage.csv", newline="") as f:
        return next(float(r["time"]) for r in csv.DictReader(f) if float(r["explored_fraction"]) >= 1.0)


def main():
    args = sys.argv[1:]
    (csv_file,) = csv_option(args)
    table = []
    for arg in args:
        start, sweep = arg.split("=", 1)
        tasks = defaultdict(lambda: [0, 0, 0.0, 0, 0.0])  # solved, total, latency sum, runs, explored-by sum
        for r in rows(f"{sweep}/runs.csv"):
            if r["completed"] != "true":
                continue
            t = tasks[(r["task_allocation"], r["strategy"])]
            t[0] += int(r["tasks_solved"])
            t[1] += int(r["tasks_total"])
            t[2] += float(r["task_latency.mean"])
            t[3] += 1
            t[4] += explored_at(sweep, r["job"])
        for r in rows(f"{sweep}/table.csv"):
            solved, total, latency, n, explored = tasks[(r["task_allocation"], r["strategy"])]
            ratio = (f"{float(r['completion_ratio_to_gebea_mean']):.2f} ± {float(r['completion_ratio_to_gebea_ci95']):.2f}"
                     if r["completion_ratio_to_gebea_mean"] else "1")
            table.append([start, r["task_allocation"], r["strategy"], f"{r['completed']}/{r['runs']}",
                          f"{float(r['completion_time_mean']):.0f} ± {float(r['completion_time_ci95']):.0f}",
                          f"{float(r['completion_over_lower_bound_mean']):.2f} ± "
                          f"{float(r['completion_over_lower_bound_ci95']):.2f}", ratio, f"{explored / n:.0f}",
                          f"{solved}/{total}", f"{latency / n:.0f}", f"{float(r['connected_fraction_mean']):.3f}",
                          f"{float(r['largest_network_share_mean']):.3f}", f"{float(r['overlap_cells_mean']):.0f}"])
    show(["start", "allocation", "strategy", "runs", "completion (steps)", "/ lower bound", "/ gebea (paired)",
          "all explored by (steps)", "tasks solved", "task latency (steps)", "connected_fraction",
          "largest_network_share", "overlap_cells"], table, csv_file)


if __name__ == "__main__":
    main()

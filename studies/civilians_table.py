#!/usr/bin/env python3
"""The lives table of docs/rcrs.md from the sweeps of Sakae with its civilians buried
(scenarios/sweeps/rcrs_sakae_civilians*.yaml), one per way of ranking tasks.

    python3 studies/civilians_table.py RANK=SWEEP_DIR [RANK=SWEEP_DIR ...] [--csv FILE] [--chart FILE.png]

One row per rank, allocation and strategy, over each sweep's runs (seeds 1..30), with 95% intervals (normal
quantile): runs completed, completion in grid steps, civilians saved and dead, the score
(rcrs-server's RSL21), the civilians found while still alive, the rescue's wait (steps from a
civilian's discovery to its rescue, over those saved, averaged per run), and, for the roaming rows,
the lives the paper's allocation over the honest radio costs against the oracle: per seed the oracle's
saved minus roaming's, paired. Prints the table, and keeps it as FILE
(bench/results/<machine>/rcrs_sakae_civilians.csv, which the docs show). With --chart, draws the
civilians saved and dead over the first steps of the first sweep, the mean over the seeds, each run's curves read from
its tasks' solved_at and died_at.
"""
import json
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from results import ci, csv_option, file_option, rows, show  # noqa: E402

CHART_STEPS = 450  # past the last death (step 376 at the default injuries): nothing changes after it


def rescues(sweep, job):
    """The run's civilians found alive, the waits of those saved (found to dug out, in steps), and per
    step up to CHART_STEPS how many were saved and dead by then."""
    with open(f"{sweep}/runs/{job}/summary.json") as f:
        tasks = json.load(f)["tasks"]
    found_alive = sum(1 for t in tasks if t["found_at"] >= 0 and (t["died_at"] < 0 or t["found_at"] < t["died_at"]))
    waits = [t["solved_at"] - t["found_at"] for t in tasks if t["solved_at"] >= 0]
    saved, dead = [0] * (CHART_STEPS + 1), [0] * (CHART_STEPS + 1)
    for t in tasks:
        for at, curve in ((t["solved_at"], saved), (t["died_at"], dead)):
            if 0 <= at <= CHART_STEPS:
                curve[at] += 1
    for curve in (saved, dead):
        for step in range(1, CHART_STEPS + 1):
            curve[step] += curve[step - 1]
    return found_alive, waits, saved, dead


def chart(runs, path):
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2), sharex=True)
    colours = {}
    for (allocation, strategy), rs in sorted(runs.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        colour = colours.setdefault(strategy, f"C{len(colours)}")
        style = "-" if allocation == "roaming" else "--"
        for axis, key in ((left, "saved_curve"), (right, "dead_curve")):
            mean = [sum(r[key][step] for r in rs) / len(rs) for step in range(CHART_STEPS + 1)]
            axis.plot(range(CHART_STEPS + 1), mean, style, color=colour, label=f"{strategy}, {allocation}")
    total = next(iter(runs.values()))[0]["total"]
    for axis, what in ((left, "saved"), (right, "dead")):
        axis.set_xlabel("grid step")
        axis.set_ylabel(f"civilians {what} (of {total}), mean of {len(next(iter(runs.values())))} seeds")
        axis.set_ylim(0, total if what == "dead" else None)
        axis.set_xlim(0, CHART_STEPS)
        axis.grid(alpha=0.3)
    left.set_ylim(bottom=0)
    right.legend(fontsize=8, loc="center right")
    fig.suptitle("Sakae, 299 buried civilians: rescued and dead over time (solid: roaming, dashed: oracle)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def read_sweep(sweep):
    """(allocation, strategy) -> each run's figures."""
    runs = defaultdict(list)
    for r in rows(f"{sweep}/runs.csv"):
        found_alive, waits, saved, dead = rescues(sweep, r["job"])
        runs[(r["task_allocation"], r["strategy"])].append({
            "seed": int(r["seed"]), "completed": r["completed"] == "true",
            "completion": float(r["completion_time"]), "saved": int(r["civilians.saved"]),
            "dead": int(r["civilians.dead"]), "total": int(r["civilians.total"]), "score": float(r["score"]),
            "found_alive": found_alive, "wait": sum(waits) / len(waits) if waits else None,
            "saved_curve": saved, "dead_curve": dead})
    return runs


def main():
    args = sys.argv[1:]
    (csv_file,) = csv_option(args)
    chart_file = file_option(args, "--chart")
    table = []
    for n, arg in enumerate(args):
        rank, sweep = arg.split("=", 1)
        runs = read_sweep(sweep)
        if n == 0 and chart_file:
            chart(runs, chart_file)
        for (allocation, strategy), rs in runs.items():
            done = [r["completion"] for r in rs if r["completed"]]
            waits = [r["wait"] for r in rs if r["wait"] is not None]
            cost = ""
            if allocation == "roaming" and ("oracle", strategy) in runs:
                oracle = {r["seed"]: r["saved"] for r in runs[("oracle", strategy)]}
                cost = ci([oracle[r["seed"]] - r["saved"] for r in rs if r["seed"] in oracle])
            table.append([rank, allocation, strategy, f"{len(done)}/{len(rs)}", ci(done, 0) if done else "-",
                          f"{ci([r['saved'] for r in rs])} / {rs[0]['total']}", ci([r["dead"] for r in rs]),
                          ci([r["score"] for r in rs], 2), ci([r["found_alive"] for r in rs]),
                          ci(waits, 0) if waits else "-", cost])
    show(["rank", "allocation", "strategy", "runs", "completion (steps)", "saved", "dead", "score", "found alive",
          "rescue wait (steps)", "lives roaming costs (oracle - roaming, paired)"], table, csv_file)


if __name__ == "__main__":
    main()

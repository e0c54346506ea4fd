#!/usr/bin/env python3
"""The disaster table of docs/rcrs.md from the sweep of Sakae with its civilians buried and its buildings
burning (scenarios/sweeps/rcrs_sakae_disaster.yaml).

    python3 studies/disaster_table.py SWEEP_DIR [--csv FILE] [--chart FILE.png]

One row per allocation and strategy, over the sweep's runs (seeds 1..30), with 95% intervals (normal
quantile): runs completed, civilians saved, the score (rcrs-server's RSL21), buildings burnt out,
rcrs-server's building damage score, fires put out and fires found, the fire's wait (steps from a fire's
discovery to its being put out, over those put out) beside how long a fire found burns on (to burnt out,
over those that burnt out), the rescue's wait (steps from a civilian's discovery to its rescue, over
those saved), each averaged per run, and, for the roaming rows, what
the paper's allocation over the honest radio costs against the oracle, paired per seed: lives (oracle's
saved minus roaming's) and buildings (roaming's burnt out minus the oracle's). Prints the table, and
keeps it as FILE (bench/results/<machine>/rcrs_sakae_disaster.csv, which the docs show). With --chart,
draws the buildings burning and burnt out and the civilians saved over the first steps, the mean over
the seeds, from each run's coverage.csv.
"""
import csv
import json
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from results import ci, csv_option, file_option, rows, show  # noqa: E402

CHART_STEPS = 400  # past the last building burning and the last death in every run measured


def run_figures(sweep, job):
    """A run's fires found and put out, its rescues' waits, and per step up to CHART_STEPS its buildings
    burning and burnt out and its civilians saved."""
    with open(f"{sweep}/runs/{job}/summary.json") as f:
        summary = json.load(f)
    fires = [t for t in summary["tasks"] if t["kind"] == "fire"]
    waits = [t["solved_at"] - t["found_at"] for t in summary["tasks"] if t["kind"] == "rescue" and t["solved_at"] >= 0]
    fought = [t["solved_at"] - t["found_at"] for t in fires if t["found_at"] >= 0 and t["solved_at"] >= 0]
    lost = [t["burnt_out_at"] - t["found_at"] for t in fires if t["found_at"] >= 0 and t["burnt_out_at"] >= 0]
    mean = lambda v: sum(v) / len(v) if v else None  # noqa: E731
    curves = {"burning": [0] * (CHART_STEPS + 1), "burnt_out": [0] * (CHART_STEPS + 1),
              "saved": [0] * (CHART_STEPS + 1)}
    with open(f"{sweep}/runs/{job}/coverage.csv") as f:
        for line in csv.DictReader(f):
            step = int(line["time"])
            if step > CHART_STEPS:
                break
            curves["burning"][step] = int(line["buildings_burning"])
            curves["burnt_out"][step] = int(line["buildings_burnt_out"])
            curves["saved"][step] = int(line["civilians_saved"])
    return {"fires_found": sum(t["found_at"] >= 0 for t in fires),
            "fires_put_out": sum(t["solved_at"] >= 0 for t in fires),
            "wait": mean(waits), "fire_wait": mean(fought), "burns_on": mean(lost),
            "buildings": summary["buildings"]["total"], "curves": curves}


def read_sweep(sweep):
    """(allocation, strategy) -> each run's figures."""
    runs = defaultdict(list)
    for r in rows(f"{sweep}/runs.csv"):
        figures = run_figures(sweep, r["job"])
        figures.update({"seed": int(r["seed"]), "completed": r["completed"] == "true",
                        "saved": int(r["civilians.saved"]), "total": int(r["civilians.total"]),
                        "score": float(r["score"]), "burnt_out": int(r["buildings.burnt_out"]),
                        "building_score": float(r["building_score"])})
        runs[(r["task_allocation"], r["strategy"])].append(figures)
    return runs


def chart(runs, path):
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), sharex=True)
    colours = {}
    for (allocation, strategy), rs in sorted(runs.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        colour = colours.setdefault(strategy, f"C{len(colours)}")
        style = "-" if allocation == "roaming" else "--"
        for axis, key in zip(axes, ("burning", "burnt_out", "saved")):
            mean = [sum(r["curves"][key][step] for r in rs) / len(rs) for step in range(CHART_STEPS + 1)]
            axis.plot(range(CHART_STEPS + 1), mean, style, color=colour, label=f"{strategy}, {allocation}")
    any_runs = next(iter(runs.values()))
    labels = (f"buildings burning (of {any_runs[0]['buildings']})", f"buildings burnt out (of {any_runs[0]['buildings']})",
              f"civilians saved (of {any_runs[0]['total']})")
    for axis, label in zip(axes, labels):
        axis.set_xlabel("grid step")
        axis.set_ylabel(f"{label}, mean of {len(any_runs)} seeds")
        axis.set_xlim(0, CHART_STEPS)
        axis.set_ylim(bottom=0)
        axis.grid(alpha=0.3)
    axes[1].set_ylim(0, any_runs[0]["buildings"])
    axes[2].legend(fontsize=8, loc="lower right")
    fig.suptitle("Sakae burning, 10 fires at step 0 and 299 buried civilians (solid: roaming, dashed: oracle)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main():
    args = sys.argv[1:]
    (csv_file,) = csv_option(args)
    chart_file = file_option(args, "--chart")
    (sweep,) = args
    runs = read_sweep(sweep)
    if chart_file:
        chart(runs, chart_file)
    table = []
    for (allocation, strategy), rs in sorted(runs.items(), key=lambda kv: (kv[0][1], kv[0][0] != "roaming")):
        waits = [r["wait"] for r in rs if r["wait"] is not None]
        fire_waits = [r["fire_wait"] for r in rs if r["fire_wait"] is not None]
        burns_on = [r["burns_on"] for r in rs if r["burns_on"] is not None]
        lives = buildings = ""
        if allocation == "roaming" and ("oracle", strategy) in runs:
            oracle = {r["seed"]: r for r in runs[("oracle", strategy)]}
            paired = [(oracle[r["seed"]], r) for r in rs if r["seed"] in oracle]
            lives = ci([o["saved"] - r["saved"] for o, r in paired])
            buildings = ci([r["burnt_out"] - o["burnt_out"] for o, r in paired])
        table.append([allocation, strategy, f"{sum(r['completed'] for r in rs)}/{len(rs)}",
                      f"{ci([r['saved'] for r in rs])} / {rs[0]['total']}", ci([r["score"] for r in rs], 2),
                      f"{ci([r['burnt_out'] for r in rs], 0)} / {rs[0]['buildings']}",
                      ci([r["building_score"] for r in rs], 3), ci([r["fires_put_out"] for r in rs]),
                      ci([r["fires_found"] for r in rs]), ci(fire_waits) if fire_waits else "-",
                      ci(burns_on) if burns_on else "-", ci(waits, 0) if waits else "-", lives, buildings])
    show(["allocation", "strategy", "runs completed", "civilians saved", "score", "buildings burnt out",
          "building score", "fires put out", "fires found", "fire wait (steps)", "found fire burns on (steps)",
          "rescue wait (steps)",
          "lives roaming costs (paired)", "buildings roaming costs (paired)"], table, csv_file)


if __name__ == "__main__":
    main()

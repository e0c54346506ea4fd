"""The motion/grid comparison against crowding (docs/crowds.md) from studies/crowd/crowding.yaml's runs.csv:
one row per robot count, rubble density and strategy, and a chart. Paired seeds: each ratio is the mean
over seeds of motion steps / grid steps of the same seed. A step at the motion level is
completion_seconds / motion.seconds_per_step (the time to cross a cell at full speed). The lost steps
are robot-steps a driving robot fell short of full speed towards its waypoint, by reason, per robot."""
import argparse
import csv
import sys
from collections import defaultdict
from statistics import mean

CELLS = 14 * 12  # studies/crowd/crowd.yaml's map
REASONS = ("queue", "avoid", "turn", "arrive", "cruise")

parser = argparse.ArgumentParser()
parser.add_argument("runs")
parser.add_argument("--chart", help="write the chart (PNG) here")
args = parser.parse_args()

runs = defaultdict(dict)  # (count, rubble, strategy) -> {(level, seed): row}
for r in csv.DictReader(open(args.runs)):
    if r["completed"] != "true":
        sys.exit(f"{r['job']} did not complete: the comparison needs every run")
    runs[(int(r["robots.count"]), r["motion.rubble_density"], r["strategy"])][(r["level"], r["seed"])] = r

rows = []
for (count, rubble, strategy), by in sorted(runs.items(), key=lambda kv: (kv[0][1], kv[0][2], kv[0][0])):
    seeds = sorted({seed for _, seed in by})
    grid = [float(by[("grid", s)]["completion_time"]) for s in seeds]
    motion = [by[("motion", s)] for s in seeds]
    steps = [float(m["completion_seconds"]) / float(m["motion.seconds_per_step"]) for m in motion]
    row = {
        "robots": count, "robots_per_cell": f"{count / CELLS:.2f}", "rubble_density": rubble, "strategy": strategy,
        "runs": len(seeds), "grid_steps": f"{mean(grid):.1f}", "motion_steps": f"{mean(steps):.1f}",
        "motion_over_grid": f"{mean(m / g for m, g in zip(steps, grid)):.3f}",
        "transit_steps_mean": f"{mean(float(m['motion.transit_steps.mean']) for m in motion):.3f}",
        "transit_steps_p95": f"{mean(float(m['motion.transit_steps.p95']) for m in motion):.2f}",
    }
    for reason in REASONS:
        row[f"lost_{reason}_per_robot"] = f"{mean(float(m['motion.lost_steps.' + reason]) for m in motion) / count:.2f}"
    row["escapes"] = f"{mean(int(m['motion.escapes']) for m in motion):.1f}"
    row["rooms_made"] = f"{mean(int(m['motion.rooms_made']) for m in motion):.1f}"
    rows.append(row)

w = csv.DictWriter(sys.stdout, fieldnames=list(rows[0]), lineterminator="\n")
w.writeheader()
w.writerows(rows)

if args.chart:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rubbles = sorted({r["rubble_density"] for r in rows})
    strategies = list(dict.fromkeys(r["strategy"] for r in rows))
    fig, axes = plt.subplots(2, len(rubbles), figsize=(5 * len(rubbles), 7), sharex=True, sharey="row")
    for j, rubble in enumerate(rubbles):
        for strategy in strategies:
            pts = [r for r in rows if r["rubble_density"] == rubble and r["strategy"] == strategy]
            x = [float(r["robots_per_cell"]) for r in pts]
            axes[0][j].plot(x, [float(r["motion_over_grid"]) for r in pts], marker="o", label=strategy)
            axes[1][j].plot(x, [float(r["lost_queue_per_robot"]) + float(r["lost_avoid_per_robot"]) for r in pts],
                            marker="o", label=strategy)
        axes[0][j].set_title(f"rubble density {rubble}")
        axes[1][j].set_xlabel("robots per cell")
    axes[0][0].set_ylabel("motion steps / grid steps")
    axes[1][0].set_ylabel("steps lost queueing + avoiding, per robot")
    axes[0][0].legend()
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    fig.suptitle("The motion level against the grid model as the crowd thickens (14 x 12 cells, 5 seeds)")
    fig.tight_layout()
    fig.savefig(args.chart, dpi=90)

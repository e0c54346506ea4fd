#!/usr/bin/env python3
"""The motion/grid timing table of docs/model.md: every shipped scenario at both levels with its own strategy
(and parallel alignment and frontier on the paper scenario), over paired seeds.

Usage: studies/motion_table.py [BUILD_DIR [RUNS]] [--csv FILE]   (runs hexswarm compare; prints the table,
and keeps it as FILE: bench/results/<machine>/motion_grid.csv, which the docs show)
"""
import json
import subprocess
import sys
import tempfile

from results import csv_option, pm, show

args = sys.argv[1:]
(csv_file,) = csv_option(args)
build = args[0] if args else "build"
runs = args[1] if len(args) > 1 else "10"
cases = [("paper_fig4", "gebea"), ("paper_fig4", "parallel_alignment"), ("paper_fig4", "frontier"),
         ("corner", "gebea"), ("blocked", "gebea"), ("lossy_radio", "gebea"), ("strays", "gebea"),
         ("failures", "gebea"), ("motion_demo", "gebea"), ("dense", "gebea"), ("large", "gebea")]
rows = []
with tempfile.TemporaryDirectory() as tmp:
    for scenario, strategy in cases:
        out = f"{tmp}/{scenario}-{strategy}"
        subprocess.run([f"{build}/hexswarm", "compare", f"scenarios/{scenario}.yaml", "--runs", runs,
                        "--strategies", strategy, "--levels", "grid,motion", "--out", out],
                       check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(f"{out}/compare.json") as f:
            j = json.load(f)
        g, m = j["strategies"][strategy], j["strategies"][strategy + "@motion"]
        ratio = j["ratios"][f"{strategy}/{strategy}@motion"]
        lost = m["lost_steps"]
        done = f" ({m['completed']}/{m['runs']} completed)" if m["completed"] != m["runs"] else ""
        rows.append([scenario, strategy, pm(g["completion_time"]), pm(m["completion_time"]) + done,
                     f"{1 / ratio['mean']:.3f}", f"{m['transit_steps']['mean']:.2f} / {m['transit_steps']['p95']:.2f}",
                     " / ".join(f"{lost[k]['mean']:.0f}" for k in ("turn", "avoid", "queue", "arrive")),
                     sum(m["collisions"].values()), f"{m['min_clearance']:.3f}"])
show(["scenario", "strategy", "grid (steps)", "motion (s / seconds_per_step)", "motion / grid (paired)",
      "transit mean / p95 (steps)", "lost robot-steps: turn / avoid / queue / arrive", "contacts",
      "min clearance (m)"], rows, csv_file)
print(f"\nSeeds 1..{runs}, mean ± 95% CI. motion / grid is 1 / mean(grid / motion) over the paired seeds.")

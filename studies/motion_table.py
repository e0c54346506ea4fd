#!/usr/bin/env python3
"""The motion/grid timing table of docs/model.md: every shipped scenario at both levels with its own strategy
(and parallel alignment on the paper scenario), over paired seeds.

Usage: studies/motion_table.py [BUILD_DIR [RUNS]]   (prints a Markdown table; runs hexswarm compare)
"""
import json
import subprocess
import sys
import tempfile

build = sys.argv[1] if len(sys.argv) > 1 else "build"
runs = sys.argv[2] if len(sys.argv) > 2 else "10"
cases = [("paper_fig4", "gebea"), ("paper_fig4", "parallel_alignment"), ("paper_fig4", "frontier"),
         ("corner", "gebea"), ("blocked", "gebea"), ("lossy_radio", "gebea"), ("strays", "gebea"),
         ("failures", "gebea"), ("motion_demo", "gebea"), ("dense", "gebea"), ("large", "gebea")]
pm = lambda s, d=1: f"{s['mean']:.{d}f} ± {s['ci95']:.{d}f}"
print("| scenario | strategy | grid (steps) | motion (s / seconds_per_step) | motion / grid (paired) | transit mean / p95 "
      "(steps) | lost robot-steps: turn / avoid / queue / arrive | contacts | min clearance (m) |")
print("|---|---|---|---|---|---|---|---|---|")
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
        contacts = sum(m["collisions"].values())
        done = f" ({m['completed']}/{m['runs']} completed)" if m["completed"] != m["runs"] else ""
        print(f"| {scenario} | {strategy} | {pm(g['completion_time'])} | {pm(m['completion_time'])}{done} "
              f"| {1 / ratio['mean']:.3f} | {m['transit_steps']['mean']:.2f} / {m['transit_steps']['p95']:.2f} "
              f"| {lost['turn']['mean']:.0f} / {lost['avoid']['mean']:.0f} / {lost['queue']['mean']:.0f} / "
              f"{lost['arrive']['mean']:.0f} | {contacts} | {m['min_clearance']:.3f} |")
print(f"\nSeeds 1..{runs}, mean ± 95% CI. motion / grid is 1 / mean(grid / motion) over the paired seeds.")

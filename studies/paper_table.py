#!/usr/bin/env python3
"""The paper table of docs/reproduction.md: GEBEA under each router-consult setting and each comm.share, against
parallel alignment, over 30 paired seeds of scenarios/paper_fig4.yaml.

Usage: studies/paper_table.py [BUILD_DIR] [--csv FILE]   (runs hexswarm compare six times; prints the
table, and keeps it as FILE: bench/results/<machine>/paper_table.csv, which the docs show)
"""
import json
import subprocess
import sys
import tempfile

from results import csv_option, pm, show

args = sys.argv[1:]
(csv_file,) = csv_option(args)
build = args[0] if args else "build"
rows = []
with tempfile.TemporaryDirectory() as tmp:
    for share in ("global", "network"):
        for consult in ("off", "alarm", "alarm_at_target"):
            out = f"{tmp}/{share}-{consult}"
            subprocess.run([f"{build}/hexswarm", "compare", "scenarios/paper_fig4.yaml", "--runs", "30",
                            "--strategies", "gebea,parallel_alignment", "--set", f"comm.share={share}",
                            "--set", f"gebea.consult={consult}", "--out", out],
                           check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            with open(f"{out}/compare.json") as f:
                j = json.load(f)
            g = j["strategies"]["gebea"]
            r = j["ratios"]["gebea/parallel_alignment"]
            rows.append([share, consult, pm(g["completion_time"]), pm(r, 3),
                         pm(g["completion_over_lower_bound"], 3), pm(g["overlap_cells"]),
                         pm(g["connected_fraction"], 3), pm(g["largest_network_share"], 3),
                         f"{g['strategy_counters']['consult_waits']['mean']:.0f}",
                         f"{g['strategy_counters']['stall_fallbacks']['mean']:.0f}"])
    pa = j["strategies"]["parallel_alignment"]["completion_time"]
show(["comm.share", "consult", "completion (steps)", "gebea / parallel_alignment", "completion / lower bound",
      "overlap_cells", "connected_fraction", "largest_network_share", "consult waits", "stall fallbacks"], rows,
     csv_file)
print(f"\nparallel_alignment (reconstruction): {pm(pa)} steps. "
      "Means ± 95% CI over seeds 1..30; ratios are per seed, then averaged.")

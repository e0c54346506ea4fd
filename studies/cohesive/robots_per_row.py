#!/usr/bin/env python3
"""cohesive's formation against its cohesion: the paper's team with 1 (the default's choice), 2, 3 and 5
robots a row (cohesive.robots_per_row) on the paper's map, with rubble, with failures (the shipped one,
and robot 4 alone failing at tick 200), over 30 paired seeds, beside parallel alignment on the same
seeds (completion as the paired ratio over the seeds both complete). Writes one row per scenario and
setting to OUT (a CSV), the table aside first then moved into place. Usage: studies/cohesive/robots_per_row.py [BINARY [OUT]]
(defaults build/hexswarm, bench/results/epyc-2core-vm/cohesive_robots_per_row.csv)
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

binary = sys.argv[1] if len(sys.argv) > 1 else "build/hexswarm"
out = sys.argv[2] if len(sys.argv) > 2 else "bench/results/epyc-2core-vm/cohesive_robots_per_row.csv"
RUNS = 30
SETTINGS = [0, 2, 3, 5]  # 0: the default's choice, one robot a row for the paper's team on 20 rows
ONE_FAILURE = "--set", "failures=[{robot: 4, at: 200}]"
WORKLOADS = [  # (name in the table, scenario, extra arguments)
    ("paper_fig4", "scenarios/paper_fig4.yaml", ()),
    ("blocked", "scenarios/blocked.yaml", ()),
    ("failures", "scenarios/failures.yaml", ()),
    ("one_failure", "scenarios/paper_fig4.yaml", ONE_FAILURE),
]


def compare(tmp, scenario, extra, per_row):
    where = os.path.join(tmp, str(per_row))
    r = subprocess.run([binary, "compare", scenario, "--runs", str(RUNS), "--strategies", "cohesive,parallel_alignment",
                        "--out", where, "--set", f"cohesive.robots_per_row={per_row}", *extra],
                       capture_output=True, text=True)
    if r.returncode not in (0, 1) or not os.path.exists(os.path.join(where, "compare.json")):
        sys.exit(f"{scenario}: {r.stderr.strip()}")  # exit 1 alone is a run in which every robot failed
    with open(os.path.join(where, "compare.json")) as f:
        return json.load(f)


rows = []
with tempfile.TemporaryDirectory() as tmp:
    for name, scenario, extra in WORKLOADS:
        for per_row in SETTINGS:
            d = compare(tmp, scenario, extra, per_row)
            c, pa = d["strategies"]["cohesive"], d["strategies"]["parallel_alignment"]
            ratio = d["ratios"]["cohesive/parallel_alignment"]  # paired, over the seeds both complete
            rows.append({
                "workload": name, "robots_per_row": per_row or 1, "runs": c["runs"], "completed": c["completed"],
                "completion": round(c["completion_time"]["mean"], 1),
                "completion_over_pa": round(ratio["mean"], 3), "completion_over_pa_ci95": round(ratio["ci95"], 3),
                "largest_network_share": round(c["largest_network_share"]["mean"], 3),
                "largest_network_share_ci95": round(c["largest_network_share"]["ci95"], 3),
                "connected_fraction": round(c["connected_fraction"]["mean"], 3),
                "reconnect_time": round(c["reconnect_time"]["mean"], 1),
                "never_reconnected": round(c["never_reconnected"]["mean"], 2),
                "pa_largest_network_share": round(pa["largest_network_share"]["mean"], 3),
            })
            print(name, per_row or 1, rows[-1]["completion_over_pa"], rows[-1]["largest_network_share"], flush=True)
os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
with open(out + ".part", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
os.replace(out + ".part", out)
print("wrote", out)

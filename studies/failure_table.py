#!/usr/bin/env python3
"""The failure tables of docs/reproduction.md, over 30 paired seeds of scenarios/paper_fig4.yaml:
completion against the failure rate for gebea and parallel alignment, and false de-listings against
comm.loss (gebea, comm.hop_latency 0).

Usage: studies/failure_table.py [BUILD_DIR] [--csv RATES_FILE LOSS_FILE]   (runs hexswarm compare 7
times; prints both tables, and keeps them as the two files: bench/results/<machine>/failure_rates.csv
and false_delistings.csv, which the docs show)
"""
import json
import subprocess
import sys
import tempfile

from results import csv_option, pm, show

args = sys.argv[1:]
rates_csv, loss_csv = csv_option(args, 2)
build = args[0] if args else "build"


def compare(tmp, name, sets, strategies="gebea,parallel_alignment"):
    out = f"{tmp}/{name}"
    cmd = [f"{build}/hexswarm", "compare", "scenarios/paper_fig4.yaml", "--runs", "30", "--strategies", strategies,
           "--out", out]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # exit 1 when a run did not complete
    with open(f"{out}/compare.json") as f:
        return json.load(f)


with tempfile.TemporaryDirectory() as tmp:
    rows = []
    for rate in ("0", "0.0005", "0.001", "0.002"):
        j = compare(tmp, f"rate{rate}", [f"failures=[{{rate: {rate}}}]"])
        r = j["ratios"]["gebea/parallel_alignment"]
        for s in ("gebea", "parallel_alignment"):
            e = j["strategies"][s]
            ratio = f"{pm(r, 3)} ({r['pairs']})" if s == "gebea" and r["pairs"] > 1 else ""
            completion = pm(e["completion_time"]) if e["completed"] else "-"
            rows.append([rate, s, f"{e['completed']}/30", completion, pm(e["robots_failed"]),
                         pm(e["explorations_interrupted"]), ratio])
    show(["failure rate (per robot and step)", "strategy", "completed runs", "completion (steps, completed runs)",
          "robots failed", "explorations interrupted", "gebea / parallel_alignment (pairs)"], rows, rates_csv)
    print()
    rows = []
    for loss in ("0", "0.1", "0.3"):
        e = compare(tmp, f"loss{loss}", [f"comm.loss={loss}"], "gebea")["strategies"]["gebea"]
        rows.append([loss, pm(e["completion_time"]), pm(e["delistings"]), pm(e["false_delistings"]),
                     pm(e["overlap_cells"])])
    show(["comm.loss", "completion (steps)", "de-listings", "false de-listings", "overlap_cells"], rows, loss_csv)

#!/usr/bin/env python3
"""The failure tables of docs/reproduction.md, over 30 paired seeds of scenarios/paper_fig4.yaml:
completion against the failure rate for gebea and parallel alignment, and false de-listings against
comm.loss (gebea, comm.hop_latency 0).

Usage: studies/failure_table.py [BUILD_DIR]   (prints Markdown; runs hexswarm compare 7 times)
"""
import json
import subprocess
import sys
import tempfile

build = sys.argv[1] if len(sys.argv) > 1 else "build"


def compare(tmp, name, sets, strategies="gebea,parallel_alignment"):
    out = f"{tmp}/{name}"
    args = [f"{build}/hexswarm", "compare", "scenarios/paper_fig4.yaml", "--runs", "30", "--strategies", strategies,
            "--out", out]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # exit 1 when a run did not complete
    with open(f"{out}/compare.json") as f:
        return json.load(f)


pm = lambda s, d=1: f"{s['mean']:.{d}f} ± {s['ci95']:.{d}f}"
with tempfile.TemporaryDirectory() as tmp:
    print("| failure rate (per robot-tick) | strategy | completed runs | completion (ticks, completed runs) "
          "| robots failed | explorations interrupted | gebea / parallel_alignment (pairs) |")
    print("|---|---|---|---|---|---|---|")
    for rate in ("0", "0.0005", "0.001", "0.002"):
        j = compare(tmp, f"rate{rate}", [f"failures=[{{rate: {rate}}}]"])
        r = j["ratios"]["gebea/parallel_alignment"]
        for s in ("gebea", "parallel_alignment"):
            e = j["strategies"][s]
            ratio = f"{pm(r, 3)} ({r['pairs']})" if s == "gebea" and r["pairs"] > 1 else ""
            print(f"| {rate} | {s} | {e['completed']}/30 | {pm(e['completion_time'])} | {pm(e['robots_failed'])} "
                  f"| {pm(e['explorations_interrupted'])} | {ratio} |")
    print()
    print("| comm.loss | completion (ticks) | de-listings | false de-listings | overlap_cells |")
    print("|---|---|---|---|---|")
    for loss in ("0", "0.1", "0.3"):
        j = compare(tmp, f"loss{loss}", [f"comm.loss={loss}"], "gebea")
        e = j["strategies"]["gebea"]
        print(f"| {loss} | {pm(e['completion_time'])} | {pm(e['delistings'])} | {pm(e['false_delistings'])} "
              f"| {pm(e['overlap_cells'])} |")

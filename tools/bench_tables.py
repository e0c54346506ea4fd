#!/usr/bin/env python3
"""Prints the Markdown table of a growth benchmark's CSV (bench/results/<machine>/scale_*.csv), as
docs/benchmarks.md shows it: numbers with thousands separators, the map as WIDTH x WIDTH. With --check
DOC, checks instead that every such CSV's table stands in DOC verbatim (a test runs this).
Usage: tools/bench_tables.py CSV | tools/bench_tables.py --check docs/benchmarks.md"""
import csv
import sys


def number(text):
    value = float(text)
    return f"{int(value):,}" if value.is_integer() and "." not in text else text


def table(path):
    rows = list(csv.DictReader(open(path)))
    lines = []
    # The belief-object count is left out when no row has it (one belief for all under global sharing).
    objects = any(r["max_belief_objects"] for r in rows)
    # Files from before the connectivity columns have none.
    share = any(r.get("largest_network_share") for r in rows)
    lines.append("| robots | map | cells | wall (s) | peak RSS (MiB) | completion | lower bound |" +
                 (" max belief objects |" if objects else "") + (" largest network share |" if share else ""))
    lines.append("|---|---|---|---|---|---|---|" + ("---|" if objects else "") + ("---|" if share else ""))
    for r in rows:
        lines.append(f"| {number(r['robots'])} | {r['width']} x {r['width']} | {number(r['cells'])} | {r['wall_s']} | "
              f"{r['peak_rss_mib']} | {r['completion_time']} | {r['lower_bound']} |" +
              (f" {r['max_belief_objects']} |" if objects else "") +
              (f" {float(r['largest_network_share']):.3f} |" if share else ""))
    return "\n".join(lines) + "\n"


if sys.argv[1] == "--check":
    import pathlib
    doc = open(sys.argv[2]).read()
    results = pathlib.Path(__file__).resolve().parent.parent / "bench" / "results"
    missing = [str(p) for p in sorted(results.glob("*/scale_*.csv")) if table(p) not in doc]
    print("\n".join(f"{sys.argv[2]} lacks the table of {p}" for p in missing) or "benchmark tables: all in the docs")
    sys.exit(1 if missing else 0)
sys.stdout.write(table(sys.argv[1]))

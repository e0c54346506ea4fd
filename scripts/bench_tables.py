#!/usr/bin/env python3
"""Prints the Markdown table of a benchmark CSV (bench/results/<machine>/*.csv), as docs/benchmarks.md
shows it: numbers with thousands separators, the map as WIDTH x WIDTH.
Usage: scripts/bench_tables.py bench/results/epyc-2core-vm/scale_network.csv"""
import csv
import sys


def number(text):
    value = float(text)
    return f"{int(value):,}" if value.is_integer() and "." not in text else text


rows = list(csv.DictReader(open(sys.argv[1])))
print("| robots | map | cells | wall (s) | peak RSS (MiB) | completion | lower bound | max belief objects |")
print("|---|---|---|---|---|---|---|---|")
for r in rows:
    print(f"| {number(r['robots'])} | {r['width']} x {r['width']} | {number(r['cells'])} | {r['wall_s']} | "
          f"{r['peak_rss_mib']} | {r['completion_time']} | {r['lower_bound']} | {r['max_belief_objects']} |")

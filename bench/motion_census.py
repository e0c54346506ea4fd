"""Medians of bench/motion_census.sh's rows, as the markdown table of docs/benchmarks.md: per robots,
share standing, threads and actuation latency, the real-time factor, the thread-seconds in sensing and
steering, Box2D's step, the whole step, and the whole step over Box2D's step in the same run and over
Box2D's step alone (the one-thread, latency-0 median of the same robots and share standing)."""
import csv
import statistics
import sys
from collections import defaultdict

rows = list(csv.DictReader(open(sys.argv[1])))
groups = defaultdict(list)
for r in rows:
    groups[(int(r["robots"]), float(r["standing"]), int(r["threads"]), int(r["actuation_latency"]))].append(r)


def median(rs, key):
    return statistics.median(float(r[key]) for r in rs)


print("| robots | standing | threads | latency | runs | real-time factor | sensing (s) | steering (s) | "
      "Box2D step (s) | whole step (s) | step / Box2D, same run | step / Box2D alone | awake bodies |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for key in sorted(groups):
    robots, standing, threads, latency = key
    rs = groups[key]
    alone = median(groups[(robots, standing, 1, 0)], "box2d_s")
    step = median(rs, "step_s")
    print(f"| {robots:,} | {standing:g} | {threads} | {latency} | {len(rs)} | {median(rs, 'real_time_factor'):.1f} | "
          f"{median(rs, 'sense_s'):.2f} | {median(rs, 'steer_s'):.2f} | {median(rs, 'box2d_s'):.2f} | {step:.2f} | "
          f"{statistics.median(float(r['step_over_box2d']) for r in rs):.2f} | {step / alone:.2f} | "
          f"{median(rs, 'awake_bodies'):,.0f} |")

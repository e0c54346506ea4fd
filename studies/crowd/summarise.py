"""Rows of studies/crowd/validate.sh from a sweep's runs.csv: per radius, robots per cell, rubble density,
actuation latency and strategy, over the seeds. `faults` counts the motion level's faults: contacts, broken invariants (a
robot outside the map, in a blocked cell, or off the cell it explores) and, in a run that reached the
tick limit, each robot still on its way (stranded)."""
import argparse
import csv
import sys
from collections import defaultdict

CELLS = 14 * 12  # studies/crowd/crowd.yaml's map

parser = argparse.ArgumentParser()
parser.add_argument("runs")
parser.add_argument("--totals", action="store_true", help="print the totals over every run instead")
args = parser.parse_args()

groups = defaultdict(list)
for r in csv.DictReader(open(args.runs)):
    key = (r["motion.robot_radius"], r["robots.count"], r["motion.rubble_density"], r["motion.actuation_latency"],
           r["strategy"])
    groups[key].append(r)


def contacts(r):
    return sum(int(r[k] or 0) for k in ("collisions.robot_robot", "collisions.robot_obstacle", "collisions.robot_wall"))


def faults(r):
    return int(r["faults"] or 0)


if args.totals:
    rows = [r for rs in groups.values() for r in rs]
    print(f"{len(rows)} runs: {sum(r['completed'] == 'true' for r in rows)} completed, "
          f"{sum(contacts(r) for r in rows)} contacts, {sum(faults(r) for r in rows)} faults, "
          f"{sum(int(r['motion.escapes']) for r in rows)} escapes, "
          f"{sum(int(r['motion.rooms_made']) for r in rows)} make-room steps")
    sys.exit(0)

w = csv.writer(sys.stdout, lineterminator="\n")
w.writerow(["robot_radius", "robots", "robots_per_cell", "rubble_density", "actuation_latency", "strategy", "runs",
            "completed",
            "contacts", "faults", "escapes", "rooms_made", "completion_over_lower_bound"])
for (radius, count, rubble, latency, strategy), rs in groups.items():
    done = [float(r["completion_over_lower_bound"]) for r in rs if r["completed"] == "true"]
    w.writerow([radius, count, f"{int(count) / CELLS:.2f}", rubble, latency, strategy, len(rs),
                sum(r["completed"] == "true" for r in rs), sum(contacts(r) for r in rs),
                sum(faults(r) for r in rs), sum(int(r["motion.escapes"]) for r in rs),
                sum(int(r["motion.rooms_made"]) for r in rs),
                f"{sum(done) / len(done):.2f}" if done else ""])

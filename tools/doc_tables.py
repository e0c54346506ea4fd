#!/usr/bin/env python3
"""The docs' data tables, all made one way: each is the rendering of a CSV kept under bench/results/,
named by a marker on the line before the table,

    <!-- table: bench/results/MACHINE/NAME.csv KIND -->

KIND says how the CSV becomes the table: `rows` (a study's table as it prints it: the CSV's header is
the table's, each row a row), `growth` (bench/scale.sh's rows: numbers with thousands separators, the
map as WIDTH x WIDTH), `motion_census` (bench/motion_census.sh's repetitions: medians per robots, share
standing, threads and latency), `crowd_validation` and `crowding` (studies/crowd's rows, pivoted as
docs/crowds.md shows them), `rcrs_motion` (a motion sweep's runs.csv, per strategy), `radio_census`
(bench/radio_census.sh's rows, counts in millions), `radio_growth` (the same rows pivoted: each radio
setting's time and peak beside global sharing's), `sweep_throughput`, `python_strategy` and `viewer`
(those benchmarks' rows, units in the cells). Studies and benchmarks write their CSV; this renders it.

Usage: tools/doc_tables.py CSV [KIND]          prints the table (KIND: rows)
       tools/doc_tables.py --check DOC ...      every marked table is its CSV's rendering (a test runs this)
       tools/doc_tables.py --write DOC ...      rewrites every marked table from its CSV
"""
import csv
import decimal
import pathlib
import re
import statistics
import sys
from collections import defaultdict

ROOT = pathlib.Path(__file__).resolve().parent.parent
MARKER = re.compile(r"^<!-- table: (\S+\.csv)(?: (\w+))? -->$")


def read(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def records(path):
    """The CSV's rows as dicts by its header."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def markdown(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def rows_table(path):
    header, *rows = read(path)
    return markdown(header, rows)


def number(text):
    value = float(text)
    return f"{int(value):,}" if value.is_integer() and "." not in text else text


def growth_table(path):
    rows = records(path)
    # The belief-object count is left out when no row has it (one belief for all under global sharing).
    objects = any(r["max_belief_objects"] for r in rows)
    # Files from before the connectivity columns have none.
    share = any(r.get("largest_network_share") for r in rows)
    header = ["robots", "map", "cells", "wall (s)", "peak RSS (MiB)", "completion", "lower bound"]
    header += ["max belief objects"] * objects + ["largest network share"] * share
    body = []
    for r in rows:
        row = [number(r["robots"]), f"{r['width']} x {r['width']}", number(r["cells"]), r["wall_s"],
               r["peak_rss_mib"], r["completion_time"], r["lower_bound"]]
        if objects:
            row.append(r["max_belief_objects"])
        if share:
            row.append(f"{float(r['largest_network_share']):.3f}")
        body.append(row)
    return markdown(header, body)


def motion_census_table(path):
    """Per robots, share standing, threads and actuation latency: the real-time factor, the
    thread-seconds in sensing and steering, Box2D's step, the whole step, and the whole step over Box2D's
    step in the same run and over Box2D's step alone (the one-thread, latency-0 median of the same robots
    and share standing)."""
    groups = defaultdict(list)
    for r in records(path):
        groups[(int(r["robots"]), float(r["standing"]), int(r["threads"]), int(r["actuation_latency"]))].append(r)

    def median(rs, key):
        return statistics.median(float(r[key]) for r in rs)

    header = ["robots", "standing", "threads", "latency", "runs", "real-time factor", "sensing (s)", "steering (s)",
              "Box2D step (s)", "whole step (s)", "step / Box2D, same run", "step / Box2D alone", "awake bodies"]
    body = []
    for key in sorted(groups):
        robots, standing, threads, latency = key
        rs = groups[key]
        alone = median(groups[(robots, standing, 1, 0)], "box2d_s")
        step = median(rs, "step_s")
        body.append([f"{robots:,}", f"{standing:g}", str(threads), str(latency), str(len(rs)),
                     f"{median(rs, 'real_time_factor'):.1f}", f"{median(rs, 'sense_s'):.2f}",
                     f"{median(rs, 'steer_s'):.2f}", f"{median(rs, 'box2d_s'):.2f}", f"{step:.2f}",
                     f"{median(rs, 'step_over_box2d'):.2f}", f"{step / alone:.2f}",
                     f"{median(rs, 'awake_bodies'):,.0f}"])
    return markdown(header, body)


def crowd_validation_table(path):
    """studies/crowd/validate.sh's rows summed over rubble densities and strategies, per robot radius and
    robots per cell; escapes and make-room steps apart for each actuation latency."""
    groups = defaultdict(list)
    for r in records(path):
        groups[(r["robot_radius"], r["robots_per_cell"])].append(r)

    def total(rs, key, latency=None):
        return sum(int(r[key]) for r in rs if latency is None or r["actuation_latency"] == latency)

    header = ["robot radius (cell radii)", "robots per cell", "runs", "completed", "contacts", "faults",
              "escapes, latency 0 / 1", "make-room steps, latency 0 / 1"]
    body = [[radius, per_cell, str(total(rs, "runs")), str(total(rs, "completed")), str(total(rs, "contacts")),
             str(total(rs, "faults")), f"{total(rs, 'escapes', '0')} / {total(rs, 'escapes', '1')}",
             f"{total(rs, 'rooms_made', '0')} / {total(rs, 'rooms_made', '1')}"]
            for (radius, per_cell), rs in sorted(groups.items(), key=lambda kv: (float(kv[0][0]), float(kv[0][1])))]
    return markdown(header, body)


def two_places(text):
    """A CSV's decimal rounded half up, as one would by hand (1.065 is 1.07, which float formatting
    makes 1.06)."""
    return str(decimal.Decimal(text).quantize(decimal.Decimal("0.01"), rounding=decimal.ROUND_HALF_UP))


def crowding_table(path):
    """studies/crowd/crowding.sh's rows: motion / grid per robots per cell and rubble, one column per
    strategy, and parallel alignment's transit and escapes."""
    by = defaultdict(dict)
    for r in records(path):
        by[(r["rubble_density"], r["robots_per_cell"])][r["strategy"]] = r
    strategies = ["gebea", "frontier", "cohesive", "parallel_alignment"]
    header = ["robots per cell", "rubble", "gebea", "frontier", "cohesive", "parallel alignment",
              "parallel alignment: transit mean / p95 (steps), escapes"]
    body = []
    for (rubble, per_cell), row in sorted(by.items(), key=lambda kv: (float(kv[0][0]), float(kv[0][1]))):
        pa = row["parallel_alignment"]
        body.append([per_cell, f"{float(rubble):g}"] + [two_places(row[s]["motion_over_grid"]) for s in strategies] +
                    [f"{float(pa['transit_steps_mean']):.2f} / {pa['transit_steps_p95']}, {float(pa['escapes']):.0f}"])
    return markdown(header, body)


def rcrs_motion_table(path):
    """A motion sweep's runs.csv (scenarios/sweeps/rcrs_centre_motion.yaml), per strategy over the seeds:
    motion runs completed, contacts (robot-robot, robot-obstacle, robot-wall, summed over the runs),
    faults, the smallest clearance, the completion in grid steps at each level (the motion level's
    completion_seconds / seconds_per_step) and the paired ratio motion / grid."""
    runs = defaultdict(dict)  # strategy -> level -> seed -> row
    for r in records(path):
        runs[r["strategy"]].setdefault(r["level"], {})[r["seed"]] = r
    header = ["strategy", "motion runs completed", "contacts (robot, obstacle, wall)", "faults", "min clearance (m)",
              "grid steps, grid", "grid steps, motion", "motion / grid (paired)"]
    body = []
    for strategy, levels in runs.items():
        motion, grid = levels["motion"], levels["grid"]
        done = [r for r in motion.values() if r["completed"] == "true"]
        contacts = [sum(int(r[f"collisions.{k}"]) for r in motion.values())
                    for k in ("robot_robot", "robot_obstacle", "robot_wall")]
        g = statistics.mean(float(r["completion_time"]) for r in grid.values() if r["completed"] == "true")
        m = statistics.mean(float(r["completion_time"]) for r in done)
        ratio = statistics.mean(float(motion[s]["completion_time"]) / float(grid[s]["completion_time"])
                                for s in motion if motion[s]["completed"] == "true" and grid[s]["completed"] == "true")
        body.append([strategy, f"{len(done)}/{len(motion)}", ", ".join(map(str, contacts)),
                     str(sum(int(r["faults"]) for r in motion.values())),
                     f"{min(float(r['min_clearance']) for r in motion.values()):.3f}", f"{g:.0f}", f"{m:.0f}",
                     f"{ratio:.3f}"])
    return markdown(header, body)


def count(text):
    """A census count: thousands separators, or millions and billions to one decimal; empty stays empty."""
    if not text:
        return ""
    n = int(text)
    if n >= 10**9:
        return f"{n / 10**9:.1f} billion"
    return f"{n / 10**6:.1f} million" if n >= 10**6 else f"{n:,}"


def radio_census_table(path):
    """bench/radio_census.sh's rows: per case and build, time, peak and the radio's census."""
    header = ["robots, map, ticks", "radio", "build", "wall (s)", "peak (MiB)", "messages", "deliveries",
              "entries received", "beliefs copied", "merges", "peak in flight"]
    body = []
    for r in records(path):
        ticks = "whole run" if r["ticks"] == "0" else f"first {r['ticks']} ticks"
        body.append([f"{int(r['robots']):,}, {r['width']} x {r['width']}, {ticks}", f"`{r['settings']}`", r["build"],
                     r["wall_s"], r["peak_rss_mib"]] +
                    [count(r[k]) for k in ("messages", "deliveries", "entries_received", "beliefs_copied", "merges",
                                           "peak_in_flight")])
    return markdown(header, body)


def columns_table(path, columns):
    """One table row per CSV row; columns: (header, the cell made of the CSV row) in order."""
    rows = records(path)
    return markdown([h for h, _ in columns], [[cell(r) for _, cell in columns] for r in rows])


def size(n_bytes):
    n = int(n_bytes)
    return f"{n / 1e6:.1f} MB" if n >= 10**6 else f"{n / 1e3:.0f} KB"


def sweep_throughput_table(path):
    """bench/sweep_throughput.sh's rows: each engine and slot count, best of its repetitions."""
    return columns_table(path, [("engine", lambda r: r["engine"]), ("slots", lambda r: r["slots"]),
                                ("wall s", lambda r: r["wall_s"]), ("runs/s", lambda r: f"{float(r['runs_per_s']):.0f}")])


def python_strategy_table(path):
    """bench/python_strategy.py's rows: decisions a second of a strategy in Python against the C++ one."""
    return columns_table(path, [("workload", lambda r: r["workload"]), ("strategy", lambda r: r["strategy"]),
                                ("decisions", lambda r: f"{int(r['decisions']):,}"), ("wall s", lambda r: r["wall_s"]),
                                ("decisions/s", lambda r: f"{int(r['decisions_per_s']):,}"),
                                ("against C++", lambda r: "1" if float(r["slowdown"]) == 1 else f"{r['slowdown']}x")])


def viewer_table(path):
    """bench/viewer.sh's rows: a traced run's size and how the viewer opens, seeks and plays it."""
    return columns_table(path, [
        ("run", lambda r: r["run"]), ("trace", lambda r: size(r["trace_bytes"])),
        ("frames", lambda r: f"{int(r['frames']):,}"), ("robots", lambda r: f"{int(r['robots']):,}"),
        ("cells", lambda r: f"{int(r['cells']):,}"), ("opens in", lambda r: f"{r['open_seconds']} s"),
        ("every keyframe", lambda r: f"{r['scrub_ready_seconds']} s"),
        ("a seek", lambda r: f"{int(r['seek_ms'])} ms" if int(r["seek_ms"]) < 1000 else f"{int(r['seek_ms']) / 1000:.2f} s"),
        ("plays at", lambda r: f"{float(r['play_fps']):.0f} frames/s"), ("heap", lambda r: f"{r['heap_mb']} MB")])


def radio_growth_table(path):
    """bench/radio_census.sh's rows pivoted: per robots, map and ticks, the wall time and peak of each
    radio setting, global sharing first, each with its ratio to global sharing's."""
    settings = [("comm.share=global", "`comm.share: global`"), ("comm.hop_latency=0", "network, zero latency and loss"),
                ("comm.share=network", "network, zero latency and loss"), ("comm.hop_latency=1", "`comm.hop_latency: 1`"),
                ("comm.loss=0.1", "`comm.loss: 0.1`")]
    columns = list(dict.fromkeys(label for _, label in settings))
    label_of = dict(settings)
    cases = {}
    for r in records(path):
        case = cases.setdefault((r["robots"], r["width"], r["ticks"]), {})
        case[label_of[r["settings"]]] = r
    body = []
    for (robots, width, ticks), by in cases.items():
        base = by.get(columns[0])
        row = [f"{int(robots):,}, {width} x {width}, " + ("whole run" if ticks == "0" else f"first {ticks} ticks")]
        for label in columns:
            r = by.get(label)
            if r is None:
                row.append("")
                continue
            x = float(r["wall_s"]) / float(base["wall_s"]) if base and r is not base else None
            ratio = "" if x is None else f" ({x:.1f}x)" if x < 10 else f" ({x:.0f}x)"
            row.append(f"{r['wall_s']} s{ratio}, {r['peak_rss_mib']} MiB")
        body.append(row)
    return markdown(["robots, map, ticks"] + columns, body)


KINDS = {"rows": rows_table, "growth": growth_table, "motion_census": motion_census_table,
         "crowd_validation": crowd_validation_table, "crowding": crowding_table, "rcrs_motion": rcrs_motion_table,
         "radio_census": radio_census_table, "sweep_throughput": sweep_throughput_table,
         "python_strategy": python_strategy_table, "viewer": viewer_table, "radio_growth": radio_growth_table}


def render(path, kind="rows"):
    if kind not in KINDS:
        raise SystemExit(f"unknown table kind '{kind}' (kinds: {', '.join(KINDS)})")
    return KINDS[kind](path)


def tables(lines):
    """(first and past-last line index of the table, its CSV, its kind) for each marker in the lines."""
    for i, line in enumerate(lines):
        m = MARKER.match(line.strip())
        if not m:
            continue
        end = i + 1
        while end < len(lines) and lines[end].startswith("|"):
            end += 1
        yield i + 1, end, m.group(1), m.group(2) or "rows"


def write_csv(path, header, rows):
    """For studies: keeps a table's rows as CSV, and returns the table as the docs show it."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)
    return rows_table(path)


def main(args):
    if args[0] not in ("--check", "--write"):
        sys.stdout.write(render(args[0], *args[1:2]))
        return 0
    missing, stale = [], []
    for name in args[1:]:
        doc = open(name).read()
        lines = doc.splitlines(keepends=True)
        out, at = [], 0
        for start, end, source, kind in tables(lines):
            path = ROOT / source
            if not path.exists():
                missing.append(f"{name}:{start}: the table's data {source} does not exist")
                continue
            table = render(path, kind)
            if "".join(lines[start:end]) != table:
                stale.append(f"{name}:{start}: the table is not {source}'s ({kind}); "
                             f"tools/doc_tables.py --write {name} remakes it")
            out += lines[at:start] + [table]
            at = end
        out += lines[at:]
        if args[0] == "--write" and "".join(out) != doc:
            open(name, "w").write("".join(out))
            print(f"{name}: tables rewritten")
    problems = missing + (stale if args[0] == "--check" else [])
    print("\n".join(problems) or f"doc tables: each is its data's rendering ({len(args) - 1} docs)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]) if len(sys.argv) > 1 else (print(__doc__), 2)[1])

#!/usr/bin/env python3
"""Every field the program writes is in docs/outputs.md: runs hexswarm on scenarios that between them
write every kind of field (tasks with either allocator, failures, strays, both levels, a comparison
across levels) and lists each field of summary.json, compare.json and coverage.csv the page lacks.
Usage: tests/check_outputs_doc.py HEXSWARM_BINARY SOURCE_DIR"""
import json
import pathlib
import re
import subprocess
import sys
import tempfile

binary, root = sys.argv[1], pathlib.Path(sys.argv[2])
page = (root / "docs" / "outputs.md").read_text()

documented = set()
for line in page.splitlines():
    if not line.startswith("| `"):
        continue
    items = re.findall(r"`([^`]+)`", line.split("|")[1])
    parent = items[0].rsplit(".", 1)[0] if "." in items[0] else ""
    for item in items:
        documented.add(parent + item if item.startswith(".") else item)

STAT = {"mean", "std", "ci95"}


def leaves(value, path, out, compare):
    if isinstance(value, dict):
        if compare and set(value) == STAT:
            out.add(path)  # a statistic: documented as one field
            return
        for key, child in value.items():
            if compare and path == "strategies":
                key = "S"
            elif compare and path == "ratios":
                key = "A/B"
            elif compare and path.endswith(".strategy_counters"):
                key = "NAME"
            elif compare and path.endswith(".lost_steps"):
                key = "REASON"
            leaves(child, f"{path}.{key}" if path else key, out, compare)
    elif isinstance(value, list) and value and isinstance(value[0], dict):
        for item in value:
            leaves(item, path + "[]", out, compare)
    else:
        out.add(path)


scenarios = root / "scenarios"
runs = [
    ["run", scenarios / "earthquake.yaml"],
    ["run", scenarios / "earthquake.yaml", "--set", "task_allocation=oracle"],
    ["run", scenarios / "aftershock.yaml"],
    ["run", scenarios / "failures.yaml"],
    ["run", scenarios / "strays.yaml", "--set", "gebea.stall=regroup"],
    ["run", scenarios / "paper_fig4.yaml", "--level", "motion"],
    ["run", scenarios / "paper_fig4.yaml", "--strategy", "parallel_alignment"],
    ["compare", scenarios / "earthquake.yaml", "--runs", "2", "--levels", "grid,motion"],
    ["compare", scenarios / "earthquake.yaml", "--runs", "2", "--set", "civilians.enabled=true",
     "--set", "civilians.count=4", "--set", "civilians.needs={medic: 1}"],
    ["run", scenarios / "earthquake.yaml", "--set", "civilians.enabled=true", "--set", "civilians.count=4",
     "--set", "civilians.needs={medic: 1}"],
    ["run", scenarios / "earthquake.yaml", "--set", "fire.enabled=true", "--set", "fire.random_starts=2",
     "--set", "fire.needs={medic: 1}"],
    ["compare", scenarios / "earthquake.yaml", "--runs", "2", "--set", "fire.enabled=true",
     "--set", "fire.random_starts=2", "--set", "fire.needs={medic: 1}"],
]
missing = set()
with tempfile.TemporaryDirectory() as tmp:
    for i, args in enumerate(runs):
        out = pathlib.Path(tmp) / str(i)
        subprocess.run([binary, *map(str, args), "--out", str(out)], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        fields = set()
        if args[0] == "run":
            leaves(json.loads((out / "summary.json").read_text()), "", fields, False)
            fields |= set((out / "coverage.csv").read_text().splitlines()[0].split(","))
        else:
            leaves(json.loads((out / "compare.json").read_text()), "", fields, True)
        missing |= {f for f in fields if f not in documented}
    # A sweep: plan.jsonl's keys, and runs.csv's and table.csv's columns (axes as AXIS, other strategies as S).
    out = pathlib.Path(tmp) / "sweep"
    subprocess.run([binary, "sweep", str(root / "tests" / "sweeps" / "small.yaml"), "--out", str(out)],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    meta = json.loads((out / "sweep.json").read_text())
    fields = set(json.loads((out / "plan.jsonl").read_text().splitlines()[0]))
    for name in ("runs.csv", "table.csv"):
        for column in (out / name).read_text().splitlines()[0].split(","):
            column = "AXIS" if column in meta["axes"] else column
            for s in meta["strategies"]:
                column = column.replace(f"completion_ratio_to_{s}_", "completion_ratio_to_S_")
            for stat in ("_std", "_ci95", "_pairs"):
                if column.endswith(stat) and column[: -len(stat)] + "_mean" in documented | {"completion_ratio_to_S_mean"}:
                    column = column[: -len(stat)] + "_mean"
            fields.add(column)
    missing |= {f for f in fields if f not in documented}
print("\n".join(f"docs/outputs.md lacks {f}" for f in sorted(missing)) or "outputs: every field documented")
sys.exit(1 if missing else 0)

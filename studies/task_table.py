#!/usr/bin/env python3
"""Sub-task period roaming against the oracle allocation on paired seeds: the task tables of
docs/model.md.

    python3 studies/task_table.py BUILD_DIR [RUNS] [earthquake|aftershock] [--csv FILE]

Runs `hexswarm run scenarios/SCENARIO.yaml` (default earthquake) for seeds 1..RUNS (default 30) under
each allocation, in each radio setting the scenario's table has (as shipped, then the lossy radio or
the idealised one), and prints per setting and allocation: runs completed, mean completion time, mean
task latency (steps from discovery to solution, averaged per run), mean detection (steps from a task's
appearance to its discovery), the share of robot-time planning, approaching and solving, and the task
messages sent, with 95% confidence intervals over the completed runs; then the paired per-seed ratios
roaming / oracle. Keeps the table as FILE (bench/results/<machine>/tasks_SCENARIO.csv, which the docs
show).
"""
import json
import subprocess
import sys
import tempfile

from results import ci, csv_option, mean_ci, show

SETTINGS = {
    "earthquake": [("as shipped", []), ("hop_latency 1, loss 0.2", ["comm.hop_latency=1", "comm.loss=0.2"]),
                   ("comm.share global", ["comm.share=global"])],
    "aftershock": [("as shipped", []), ("comm.share global", ["comm.share=global"])],
}


def run(build, scenario, seed, allocation, sets):
    with tempfile.TemporaryDirectory() as out:
        cmd = [f"{build}/hexswarm", "run", f"scenarios/{scenario}.yaml", "--out", out,
               "--set", f"seed={seed}", "--set", f"task_allocation={allocation}"]
        for s in sets:
            cmd += ["--set", s]
        subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL)  # exit 1 when the run did not complete
        with open(f"{out}/summary.json") as f:
            return json.load(f)


def main():
    args = sys.argv[1:]
    (csv_file,) = csv_option(args)
    build = args[0]
    runs = int(args[1]) if len(args) > 1 else 30
    scenario = args[2] if len(args) > 2 else "earthquake"
    rows = []
    for label, sets in SETTINGS[scenario]:
        results = {a: [run(build, scenario, s, a, sets) for s in range(1, runs + 1)] for a in ("oracle", "roaming")}
        for a, rs in results.items():
            done = [r for r in rs if r["completed"]]
            shares = " / ".join(f"{sum(r['period_share'][p] for r in done) / len(done):.3f}"
                                for p in ("planning", "approaching", "solving"))
            rows.append([label, a, f"{len(done)}/{len(rs)}", ci([r["completion_time"] for r in done]),
                         ci([r["task_latency"]["mean"] for r in done]),
                         ci([r["task_detection"]["mean"] for r in done]), shares,
                         f"{mean_ci([r['task_messages']['sent'] for r in done])[0]:.0f}"])
        pairs = [(a, b) for a, b in zip(results["roaming"], results["oracle"]) if a["completed"] and b["completed"]]
        rows.append([label, f"roaming / oracle (paired, {len(pairs)} seeds)", "",
                     ci([a["completion_time"] / b["completion_time"] for a, b in pairs], 2),
                     ci([a["task_latency"]["mean"] / b["task_latency"]["mean"] for a, b in pairs], 2), "", "", ""])
    show(["radio", "allocation", "completed", "completion (steps)", "task latency (steps)", "detection (steps)",
          "planning / approaching / solving share", "task messages"], rows, csv_file)


if __name__ == "__main__":
    main()

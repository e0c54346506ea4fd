#!/usr/bin/env python3
"""Sub-task period roaming against the oracle allocation on paired seeds.

    python3 studies/task_table.py BUILD_DIR [RUNS] [--scenario FILE] [--set KEY=VALUE ...]

Runs `hexswarm run FILE` (default scenarios/earthquake.yaml) for seeds 1..RUNS under each allocation and
prints, per allocation, mean completion time, mean task latency (steps from discovery to solution,
averaged per run), mean detection (steps from a task's appearance to its discovery) and the share of
robot-time per period, with 95% confidence intervals; then the paired per-seed ratios roaming / oracle.
"""
import json
import math
import subprocess
import sys
import tempfile


def ci(values):
    n = len(values)
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return mean, 1.96 * sd / math.sqrt(n)


def run(build, scenario, seed, allocation, extra):
    with tempfile.TemporaryDirectory() as out:
        cmd = [f"{build}/hexswarm", "run", scenario, "--out", out,
               "--set", f"seed={seed}", "--set", f"task_allocation={allocation}"]
        for s in extra:
            cmd += ["--set", s]
        subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL)
        with open(f"{out}/summary.json") as f:
            return json.load(f)


def main():
    build = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 and not sys.argv[2].startswith("--") else 30
    extra = [a for a in sys.argv[2:] if "=" in a]  # the values of --set KEY=VALUE
    scenario = sys.argv[sys.argv.index("--scenario") + 1] if "--scenario" in sys.argv else "scenarios/earthquake.yaml"
    results = {a: [run(build, scenario, s, a, extra) for s in range(1, runs + 1)] for a in ("roaming", "oracle")}
    for a, rs in results.items():
        done = [r for r in rs if r["completed"]]
        t, tc = ci([r["completion_time"] for r in done])
        l, lc = ci([r["task_latency"]["mean"] for r in done])
        d, dc = ci([r["task_detection"]["mean"] for r in done])
        share = {p: ci([r["period_share"][p] for r in done])[0]
                 for p in ("exploring", "arriving", "planning", "approaching", "solving")}
        msgs = ci([r["task_messages"]["sent"] for r in done])[0]
        print(f"{a}: {len(done)}/{len(rs)} completed; completion {t:.1f} ± {tc:.1f} steps; "
              f"task latency {l:.1f} ± {lc:.1f}; detection {d:.1f} ± {dc:.1f}; messages {msgs:.0f}; periods "
              + ", ".join(f"{p} {v:.3f}" for p, v in share.items()))
    pairs = [(a, b) for a, b in zip(results["roaming"], results["oracle"]) if a["completed"] and b["completed"]]
    t, tc = ci([a["completion_time"] / b["completion_time"] for a, b in pairs])
    l, lc = ci([a["task_latency"]["mean"] / b["task_latency"]["mean"] for a, b in pairs])
    print(f"paired roaming/oracle over {len(pairs)} seeds: completion {t:.2f} ± {tc:.2f}, "
          f"task latency {l:.2f} ± {lc:.2f}")


if __name__ == "__main__":
    main()

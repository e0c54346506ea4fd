#!/usr/bin/env python3
"""Stall hunt: runs a strategy at the grid level on random small maps (6-16 x 5-14 cells, 3-40 robots, no
blocked cells, random blocked cells, or a wall with one or two gaps; corner, line or center starts; explore
times up to 3, 10 or 30) and lists every map where the run does not complete. Each failing scenario is
kept in OUT_DIR to be run again; maps with cells no start reaches are refused by the reader and skipped.
Usage: studies/stall_hunt.py STRATEGY [FIRST LAST [BINARY [OUT_DIR]]]   (default seeds 0-299, build/hexswarm)
Options for every run go in HUNT_SET, space-separated KEY=VALUE (each passed as --set), e.g.
HUNT_SET="cohesive.robots_per_row=2".
"""
import os
import random
import subprocess
import sys
import tempfile

strategy = sys.argv[1]
first, last = (int(sys.argv[2]), int(sys.argv[3])) if len(sys.argv) > 3 else (0, 300)
binary = sys.argv[4] if len(sys.argv) > 4 else "build/hexswarm"
out_dir = sys.argv[5] if len(sys.argv) > 5 else "out/stall_hunt"
overrides = [arg for kv in os.environ.get("HUNT_SET", "").split() for arg in ("--set", kv)]
os.makedirs(out_dir, exist_ok=True)


def scenario(seed):
    rng = random.Random(seed)
    w, h = rng.randint(6, 16), rng.randint(5, 14)
    n = rng.randint(3, min(40, w * h // 3))
    kind = rng.choice(["wall", "random", "none"])
    blocked = set()
    if kind == "wall":
        col = rng.randint(1, w - 2)
        gaps = rng.sample(range(h), rng.randint(1, 2))
        blocked = {(col, r) for r in range(h) if r not in gaps}
    elif kind == "random":
        for _ in range(rng.randint(1, w * h // 6)):
            blocked.add((rng.randrange(w), rng.randrange(h)))
    blocked.discard((0, 0))
    return kind, f"""name: hunt{seed}
seed: {seed}
map: {{width: {w}, height: {h}, explore_time: [1, {rng.choice([3, 10, 30])}], blocked: {[list(b) for b in sorted(blocked)]}}}
robots: {{count: {n}, start: {rng.choice(["corner", "line", "center"])}}}
comm: {{range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}}
"""


runs = stalls = 0
with tempfile.TemporaryDirectory() as tmp:
    for seed in range(first, last):
        kind, text = scenario(seed)
        path = os.path.join(tmp, f"hunt{seed}.yaml")
        with open(path, "w") as f:
            f.write(text)
        r = subprocess.run([binary, "run", path, "--strategy", strategy, "--out", os.path.join(tmp, "run"), *overrides],
                           capture_output=True, text=True)
        if r.returncode == 2:
            continue  # refused: some cell cannot be reached
        runs += 1
        if r.returncode != 0:
            stalls += 1
            kept = os.path.join(out_dir, f"hunt{seed}.yaml")
            with open(kept, "w") as f:
                f.write(text)
            summary = next((l for l in r.stdout.splitlines() if " on hunt" in l), r.stderr.strip())
            print(f"{kept} ({kind}): {summary}")
print(f"{strategy}: {stalls} of {runs} maps did not complete")

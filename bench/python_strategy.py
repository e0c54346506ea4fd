"""The cost of a strategy written in Python: examples/python/nearest_free.py (frontier's rule) against
the C++ frontier on the same scenario and seed, side by side, with decisions counted and per second.
Checks that both give the same summary (the mirror decides as frontier does).
Usage: PYTHONPATH=build/python python3 bench/python_strategy.py [REPEATS]
Prints CSV: workload,strategy,decisions,wall_s,decisions_per_s,slowdown
(bench/results/<machine>/python_strategy.csv)."""
import pathlib
import sys
import time

import hexswarm

root = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(root / "examples" / "python"))
from nearest_free import NearestFree, NearestFreeNumPy  # noqa: E402

repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 3
large = {"robots.count": 1000, "map.width": 100, "map.height": 100, "robots.start": "corner"}
workloads = [
    ("paper_fig4 grid", "paper_fig4.yaml", {}, "grid"),
    ("paper_fig4 motion", "paper_fig4.yaml", {}, "motion"),
    ("1000 robots 100x100 grid", "large.yaml", large, "grid"),
]


class Counting(NearestFreeNumPy):
    decisions = 0

    def decide(self, view):
        Counting.decisions += 1
        return super().decide(view)


def best_of(fn):
    best = None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        wall = time.perf_counter() - start
        best = wall if best is None or wall < best else best
    return best, out


print("workload,strategy,decisions,wall_s,decisions_per_s,slowdown")
for label, file, overrides, level in workloads:
    sc = hexswarm.load(root / "scenarios" / file, overrides=overrides)
    Counting.decisions = 0
    hexswarm.run(sc, strategy=Counting(), level=level)
    decisions = Counting.decisions
    cpp_wall, cpp = best_of(lambda: hexswarm.run(sc, strategy="frontier", level=level).summary)
    print(f"{label},frontier (C++),{decisions},{cpp_wall:.3f},{decisions / cpp_wall:.0f},1.0")
    # The search cell by cell in Python grows with the map: at 1,000 robots it is left out (a run of
    # tens of minutes; bench/results' notes give its per-decision cost early in the run).
    mirrors = [("nearest_free_numpy (Python + NumPy)", NearestFreeNumPy)]
    if "1000" not in label:
        mirrors.insert(0, ("nearest_free (Python)", NearestFree))
    for name, cls in mirrors:
        py_wall, py = best_of(lambda: hexswarm.run(sc, strategy=cls(), level=level).summary)
        for s in (cpp, py):
            for key in ("profile", "strategy", "strategy_note"):
                s.pop(key, None)
        if cpp != py:
            sys.exit(f"{label}: {name}'s summary differs from frontier's")
        # At the motion level most of the wall time is the physics, the same for all.
        print(f"{label},{name},{decisions},{py_wall:.3f},{decisions / py_wall:.0f},{py_wall / cpp_wall:.1f}")

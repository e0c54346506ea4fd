#!/usr/bin/env python3
"""What cohesive's rows could reach at scale if the rows that start late had more robots (docs/cohesive.md,
"The row's own pace"). A model, not a run: one lane of H rows on a W-wide open map, row k formed at its
start DEPLOY x k / (H - 1) steps after the start (the robots walk there from a corner), then sweeping W
cells at the pace of studies/leapfrog_bound.py (back first), so it finishes at start_k + W x pace(m_k) / m_k.
Completion is the last row's finish. Prints CSV: the layout (every row m = robots / H, or m_k the fewest
robots that finish row k by T, for the smallest T the team can staff), its completion and its ratio to
the lower bound (cells x the mean explore time and a step, over the robots).

Usage: studies/cohesive/balanced_rows.py [ROBOTS WIDTH HEIGHT DEPLOY]   (default 10000 1000 1000 990, the
10,000-robot run of docs/cohesive.md, whose last row formed at step 990)
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from leapfrog_bound import steps_per_cell  # noqa: E402

robots, width, height, deploy = (int(a) for a in sys.argv[1:5]) if len(sys.argv) > 4 else (10000, 1000, 1000, 990)
lower_bound = width * height * ((1 + 30) / 2 + 1) / robots
most = 4 * robots // height  # the largest row the model staffs: four times the uniform one
row_steps = {m: width * steps_per_cell(m, True, cells=60000) / m for m in range(1, most + 1)}
start = [deploy * k / (height - 1) for k in range(height)]


def staff(t):
    """The fewest robots that finish every row by step t (None if some row cannot)."""
    total = 0
    for s in start:
        m = next((m for m in range(1, most + 1) if s + row_steps[m] <= t), None)
        if m is None:
            return None
        total += m
    return total


uniform = max(s + row_steps[robots // height] for s in start)
lo, hi = 0.0, uniform
while hi - lo > 1:  # the smallest completion the team can staff: staff() only falls as t grows
    mid = (lo + hi) / 2
    need = staff(mid)
    lo, hi = (lo, mid) if need is not None and need <= robots else (mid, hi)
print("layout,completion,over_lower_bound")
print(f"uniform m = {robots // height},{uniform:.0f},{uniform / lower_bound:.2f}")
print(f"balanced m_k,{hi:.0f},{hi / lower_bound:.2f}")

#!/usr/bin/env python3
"""The pace of a cohesive row on an open map, from its two rules alone (docs/cohesive.md, "What it costs").

A row of m robots stands on m consecutive cells; each explores its cell (explore times drawn uniformly
from [LO, HI] steps, as the scenarios' explore_time), and a robot whose cell is done leaps to the cell
after the row's front, m cells on, one step a cell. With `back first` (cohesive's rule: only the back
leaps, so the row stays a chain of neighbours, connected at radio range 1), the j-th cell's robot
leaves at D_j = max(D_{j-1}, D_{j-m} + m + T_j); with `any first` (whoever is done leaps; the row
breaks up) at D_j = D_{j-m} + m + T_j. Prints CSV: m, the steps a robot spends per cell explored under
each rule, and their ratio to the lower bound's per cell (the mean explore time plus the step in).

Usage: studies/leapfrog_bound.py [LO HI [CELLS]]   (default 1 30, 200000 cells a row, seed 1)
"""
import random
import sys

def steps_per_cell(m, back_first, lo=1, hi=30, cells=200000):
    rng = random.Random(1)
    leave = []
    for j in range(cells):
        t = rng.randint(lo, hi)
        # The first m cells are the row's places at the start: no leap to them.
        d = t if j < m else leave[j - m] + m + t
        if back_first and leave:
            d = max(d, leave[-1])
        leave.append(d)
    half = cells // 2  # the steady pace, past the start
    return m * (leave[-1] - leave[half]) / (cells - 1 - half)


def main():
    lo, hi = (int(sys.argv[1]), int(sys.argv[2])) if len(sys.argv) > 2 else (1, 30)
    cells = int(sys.argv[3]) if len(sys.argv) > 3 else 200000
    bound = (lo + hi) / 2 + 1
    print("robots_per_row,back_first_steps_per_cell,any_first_steps_per_cell,back_first_over_bound,"
          "any_first_over_bound")
    for m in range(1, 13):
        back, anyone = steps_per_cell(m, True, lo, hi, cells), steps_per_cell(m, False, lo, hi, cells)
        print(f"{m},{back:.2f},{anyone:.2f},{back / bound:.3f},{anyone / bound:.3f}")


if __name__ == "__main__":
    main()

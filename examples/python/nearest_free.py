"""A strategy in a dozen lines: explore where you stand if you may, otherwise go to the nearest cell
you believe free (unexplored, unclaimed, nobody on it; ties: lowest id), else wait. It is the rule of
the C++ reference `frontier`, and with global communication it decides as frontier does, decision for
decision (tests/python/test_hexswarm.py checks it). Run it at both levels:

    PYTHONPATH=build/python python3 examples/python/nearest_free.py
"""
import hexswarm
from hexswarm import Command


class NearestFree(hexswarm.Strategy):
    name = "nearest_free"
    global_knowledge = True  # as frontier: one map shared by everyone

    def reset(self, context):
        self.map = context.map

    def decide(self, view):
        b, me = view.belief, view.robot
        if not b.explored(view.cell) and not view.sensors.cell_taken() and not b.claimed_by_other(view.cell, me):
            return Command.explore(view.cell)
        seen, layer = {view.cell}, [view.cell]
        while layer:  # breadth-first, one ring of path length at a time
            layer = [n for c in layer for n in self.map.neighbours(c) if not (n in seen or seen.add(n))]
            free = [c for c in layer if not b.explored(c) and not b.claimed_by_other(c, me) and b.others_at(c, me) == 0]
            if free:
                return Command.move(min(free), b.path(view.cell, min(free)))
        return Command.wait()


class NearestFreeNumPy(NearestFree):
    """The same rule, batched: the belief's free cells and the path lengths from here as NumPy arrays,
    one call each, instead of a breadth-first search cell by cell in Python."""

    name = "nearest_free_numpy"

    def decide(self, view):
        import numpy as np

        b, me = view.belief, view.robot
        if not b.explored(view.cell) and not view.sensors.cell_taken() and not b.claimed_by_other(view.cell, me):
            return Command.explore(view.cell)
        lengths = self.map.path_lengths(view.cell)
        cells = np.flatnonzero(b.free_mask(me) & (lengths > 0))
        if cells.size == 0:
            return Command.wait()
        target = int(cells[np.lexsort((cells, lengths[cells]))[0]])  # nearest, then lowest id
        return Command.move(target, b.path(view.cell, target))


if __name__ == "__main__":
    import pathlib
    scenario = hexswarm.load(pathlib.Path(__file__).parents[2] / "scenarios" / "paper_fig4.yaml")
    for level in ("grid", "motion"):
        s = hexswarm.run(scenario, strategy=NearestFree(), level=level).summary
        print(f"{level}: {s['status']} at step {s['completion_time']}, lower bound {s['lower_bound']}, "
              f"overlap {s['overlap_cells']} cells")

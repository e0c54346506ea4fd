"""hexswarm from Python: scenarios, runs, comparisons and sweeps on the C++ core, results as pandas,
and strategies written in Python (docs/python.md).

    import hexswarm
    sc = hexswarm.load("scenarios/paper_fig4.yaml", overrides={"robots.count": 8})
    res = hexswarm.run(sc, strategy="gebea", level="grid", seed=4)
    res.summary["completion_time"], res.coverage.tail()
"""
import io
import json
import os
import warnings

from . import _core
from ._core import Command, ScenarioError, StrategyError


def _pandas():
    """pandas, or an error that says how to get it: the tables are pandas DataFrames."""
    try:
        import pandas
    except ModuleNotFoundError as e:
        raise ModuleNotFoundError(
            "hexswarm's tables (coverage, per_seed, runs.csv) are pandas DataFrames and this Python has no pandas: "
            "run Debian's /usr/bin/python3, which scripts/bootstrap.sh gives python3-pandas, or pip install pandas"
        ) from e
    return pandas

__all__ = [
    "Command", "CompareResult", "Result", "Scenario", "ScenarioError", "Strategy", "StrategyError",
    "compare", "keys", "load", "register", "run", "strategies", "sweep",
]

Scenario = _core.Scenario


def _yaml_value(value):
    """A value as --set takes it: text as it is (so "[1, 30]" is a list, as on the command line),
    anything else as JSON, which YAML reads as the same value."""
    return value if isinstance(value, str) else json.dumps(value)


def _pairs(overrides):
    return [(str(k), _yaml_value(v)) for k, v in (overrides or {}).items()]


def load(path, overrides=None):
    """The scenario in the file at `path`, with `overrides` ({"robots.count": 50}) applied as --set
    applies them. Raises ScenarioError with the command line's FILE:LINE:COL message."""
    return Scenario.load(os.fspath(path), _pairs(overrides))


def _from_yaml(text, source="<string>", overrides=None):
    return Scenario.parse(text, source, _pairs(overrides))


Scenario.from_yaml = staticmethod(_from_yaml)


class Strategy:
    """A strategy in Python. Subclass it, set `name`, and implement decide(view), returning
    Command.explore(view.cell), Command.move(cell, path) or Command.wait(keep_claim=None). The view is
    the robot's own: view.robot, view.cell, view.in_transit, view.belief (explored(c),
    claimed_by_other(c, robot), others_at(c, robot), robots(), entry(r), path(a, b)) and view.sensors
    (cell_taken(), departure_alarm(destination=None)); it is valid only during the call.
    reset(context) is called once before a run: context.map (width, height, cell_count, passable(c),
    neighbours(c), distance(a, b), path(a, b)), context.starts, context.ticks_per_step,
    context.radio_range. Set global_knowledge = True for a strategy defined with global communication
    (it then runs with comm.share: global, as frontier does)."""

    name = None
    global_knowledge = False

    def reset(self, context):
        pass

    def decide(self, view):
        raise NotImplementedError("a hexswarm.Strategy implements decide(view)")


def register(cls, description=None):
    """Registers a Strategy subclass by its `name`, so that scenarios (strategy: NAME), run(strategy=
    "NAME"), compare and sweeps can name it. Each run makes a new instance. Returns the class, so that
    it can be used as a decorator."""
    name = cls.name or cls.__name__
    _core.register_strategy(name, description or (cls.__doc__ or "a strategy written in Python").strip().split("\n")[0],
                            cls, bool(getattr(cls, "global_knowledge", False)))
    return cls


class Result:
    """One run: .summary (dict, as summary.json), .coverage (pandas DataFrame, as coverage.csv),
    .profile (the wall times), .completed, and write(dir) for the files themselves."""

    def __init__(self, output):
        self._output = output
        self.summary = json.loads(output.summary_json)
        self.profile = self.summary.get("profile", {})
        self.completed = output.completed
        self.frames = output.frames
        self._coverage = None

    @property
    def coverage(self):
        if self._coverage is None:
            pandas = _pandas()
            self._coverage = pandas.read_csv(io.StringIO(self._output.coverage_csv))
        return self._coverage

    def write(self, directory):
        """Writes summary.json and coverage.csv into `directory`, as `hexswarm run` does."""
        os.makedirs(directory, exist_ok=True)
        for name, text in (("summary.json", self._output.summary_json), ("coverage.csv", self._output.coverage_csv)):
            tmp = os.path.join(directory, "." + name + ".tmp")
            with open(tmp, "w") as f:
                f.write(text)
            os.replace(tmp, os.path.join(directory, name))


def run(scenario, strategy=None, level="grid", seed=None, frames_dir=None):
    """Runs `scenario` with `strategy`: a registered name, a Strategy instance, or None for the
    scenario's own. `seed` overrides the scenario's; `frames_dir` writes PNG frames there. The GIL is
    released while the C++ core runs, so threads can run several at once."""
    if isinstance(strategy, type):
        strategy = strategy()
    if frames_dir is not None:
        os.makedirs(frames_dir, exist_ok=True)
        frames_dir = os.fspath(frames_dir)
    return Result(_core.run(scenario, strategy, level, seed, frames_dir))


class CompareResult:
    """A comparison: .json (dict, as compare.json), .per_seed (a DataFrame: one row per entry and seed),
    .table (a DataFrame: one row per entry, with how many runs completed, completion over those, and the
    restricted mean and median over every run, as docs/outputs.md defines them), .coverage (DataFrame,
    as coverage_mean.csv), .not_completed (runs that did not complete, in all)."""

    def __init__(self, compare_json, coverage_csv):
        pandas = _pandas()
        self.json = json.loads(compare_json)
        self.coverage = pandas.read_csv(io.StringIO(coverage_csv))
        rows, table = [], []
        for entry, e in self.json["strategies"].items():
            per = e["per_seed"]
            for i in range(len(per["seed"])):
                rows.append({"strategy": entry, **{k: v[i] for k, v in per.items()}})
            restricted = e["completion_time_restricted"]
            table.append({"strategy": entry, "runs": e["runs"], "completed": e["completed"],
                          "completion_mean": e["completion_time"]["mean"] if e["completed"] else None,
                          "completion_ci95": e["completion_time"]["ci95"] if e["completed"] > 1 else None,
                          "step_limit": restricted["step_limit"], "restricted_mean": restricted["mean"],
                          "restricted_ci95": restricted["ci95"], "median": e["completion_time_median"]})
        self.per_seed = pandas.DataFrame(rows)
        self.table = pandas.DataFrame(table)
        self.not_completed = int((self.table["runs"] - self.table["completed"]).sum())
        if self.not_completed:
            warnings.warn(f"{self.not_completed} of {int(self.table['runs'].sum())} runs did not complete: "
                          "completion and the ratios are over those that did; .table's restricted mean and "
                          "median count them (docs/outputs.md)", stacklevel=3)


def compare(scenario, strategies=("gebea", "parallel_alignment", "frontier"), levels=("grid",), runs=30, threads=None):
    """Paired seeds seed .. seed+runs-1 for every strategy and level, as `hexswarm compare`."""
    return CompareResult(*_core.compare(scenario, list(strategies), list(levels), runs, threads or os.cpu_count() or 1))


def _run_job(directory, job):
    """One job of a planned sweep; a module-level function, so that process pools can pickle it."""
    return _core.run_job(directory, job)


def sweep(path, out=None, executor=None, retry_failed=False):
    """Plans the sweep file at `path` into `out` (default out/<file stem>), runs every job without a
    result, gathers, and returns runs.csv as a pandas DataFrame. `executor`: a concurrent.futures or
    Dask distributed executor to run the jobs (its map is called); default: a thread per core. Jobs in
    other processes see only the shipped strategies, not those registered in this one."""
    pandas = _pandas()
    path = os.fspath(path)
    out = os.fspath(out) if out else os.path.join("out", os.path.splitext(os.path.basename(path))[0])
    todo = _core.plan_sweep(path, out, retry_failed)
    if executor is None:
        from concurrent.futures import ThreadPoolExecutor
        with ThreadPoolExecutor(os.cpu_count() or 1) as pool:
            list(pool.map(_run_job, [out] * len(todo), todo))
    else:
        # concurrent.futures' map yields results; Dask's Client.map returns futures: wait for those too.
        for r in list(executor.map(_run_job, [out] * len(todo), todo)):
            if hasattr(r, "result"):
                r.result()
    done, failed, pending = _core.gather(out)
    table = pandas.read_csv(os.path.join(out, "runs.csv"))
    table.attrs.update(directory=out, failed=failed, pending=pending)
    return table


def strategies():
    """The registered strategies (shipped and registered from Python)."""
    return list(_core.strategy_names())


def keys():
    """Every scenario key as (key, type, default, range or choices, meaning), as `hexswarm keys`."""
    return list(_core.keys())

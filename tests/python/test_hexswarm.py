"""The Python module against the command line: the same results for the same scenario and seed, the
same errors, a Python strategy that decides as the C++ one does, failing strategies, threads.
Run by ctest (Python.Module) with HEXSWARM_BINARY and PYTHONPATH set; by hand:
    PYTHONPATH=build/python HEXSWARM_BINARY=build/hexswarm python3 -m pytest tests/python
"""
import json
import os
import pathlib
import subprocess
import sys
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import pandas
import pytest

import hexswarm

ROOT = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("HEXSWARM_BINARY", str(ROOT / "build" / "hexswarm"))
PAPER = ROOT / "scenarios" / "paper_fig4.yaml"
sys.path.insert(0, str(ROOT / "examples" / "python"))
from nearest_free import NearestFree, NearestFreeNumPy  # noqa: E402  (the examples are what is tested)


def cli(*args):
    return subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)


def without_profile(summary):
    return {k: v for k, v in summary.items() if k != "profile"}


@pytest.mark.parametrize("level", ["grid", "motion"])
def test_a_run_gives_what_the_command_line_writes(tmp_path, level):
    out = tmp_path / "run"
    done = cli("run", PAPER, "--strategy", "gebea", "--seed", 3, "--level", level, "--set", "robots.count=8",
               "--out", out)
    assert done.returncode == 0, done.stderr
    res = hexswarm.run(hexswarm.load(PAPER, overrides={"robots.count": 8}), strategy="gebea", level=level, seed=3)
    assert without_profile(res.summary) == without_profile(json.loads((out / "summary.json").read_text()))
    pandas.testing.assert_frame_equal(res.coverage, pandas.read_csv(out / "coverage.csv"))
    res.write(tmp_path / "py")
    assert (tmp_path / "py" / "coverage.csv").read_text() == (out / "coverage.csv").read_text()


def test_the_scenarios_own_strategy_and_seed_are_the_default():
    res = hexswarm.run(hexswarm.load(PAPER))
    assert res.summary["strategy"] == "gebea" and res.summary["seed"] == 1 and res.completed


def test_errors_are_the_command_lines():
    done = cli("run", PAPER, "--set", "robots.cont=5")
    with pytest.raises(hexswarm.ScenarioError) as e:
        hexswarm.load(PAPER, overrides={"robots.cont": 5})
    assert str(e.value) == done.stderr.strip()
    assert "did you mean 'count'" in str(e.value)
    with pytest.raises(hexswarm.ScenarioError) as e:
        hexswarm.Scenario.from_yaml("map: {width: 5, height: 5}\nrobots: {count: 3}\ncomm: {range: 99}\n", "mine.yaml")
    assert str(e.value) == "mine.yaml:3:15: error: comm.range: must be between 1 and 64, got 99"
    with pytest.raises(hexswarm.ScenarioError, match="no such file"):
        hexswarm.load(ROOT / "scenarios" / "missing.yaml")
    with pytest.raises(hexswarm.ScenarioError, match="unknown strategy 'gebe'; did you mean 'gebea'"):
        hexswarm.run(hexswarm.load(PAPER), strategy="gebe")


def test_options_of_a_strategy_no_run_uses_are_the_command_lines_warning():
    text = "map: {width: 8, height: 6}\nrobots: {count: 3}\ncohesive: {robots_per_row: 1}\n"
    with pytest.warns(UserWarning, match=r"mine.yaml: warning: cohesive: options of the strategy 'cohesive'"):
        assert hexswarm.run(hexswarm.Scenario.from_yaml(text, "mine.yaml"), strategy="gebea").completed
    with pytest.warns(UserWarning, match=r"\(it runs gebea, frontier\)"):
        hexswarm.compare(hexswarm.Scenario.from_yaml(text, "mine.yaml"), strategies=["gebea", "frontier"], runs=1)


@pytest.mark.parametrize("level", ["grid", "motion"])
@pytest.mark.parametrize("mirror", [NearestFree, NearestFreeNumPy])
def test_a_python_strategy_mirroring_frontier_gives_frontiers_summary(level, mirror):
    sc = hexswarm.load(PAPER)
    python = hexswarm.run(sc, strategy=mirror(), level=level).summary
    cpp = hexswarm.run(sc, strategy="frontier", level=level).summary
    for s in (python, cpp):
        for key in ("profile", "strategy", "strategy_note"):
            s.pop(key, None)
    assert python == cpp


def test_a_registered_python_strategy_is_named_by_scenarios_compare_and_sweeps(tmp_path):
    class Registered(NearestFree):
        name = "py_nearest"

    hexswarm.register(Registered)
    assert "py_nearest" in hexswarm.strategies()
    text = PAPER.read_text().replace("strategy: gebea", "strategy: py_nearest")
    sc = hexswarm.Scenario.from_yaml(text, str(PAPER))
    assert sc.strategy == "py_nearest"
    assert hexswarm.run(sc).completed
    cmp = hexswarm.compare(sc, strategies=["py_nearest", "frontier"], runs=3, threads=2)
    ratio = cmp.json["ratios"]["py_nearest/frontier"]
    assert ratio["mean"] == 1.0 and ratio["pairs"] == 3
    assert len(cmp.per_seed) == 6 and set(cmp.per_seed["strategy"]) == {"py_nearest", "frontier"}


class Raises(hexswarm.Strategy):
    name = "raises"

    def decide(self, view):
        if view.robot == 2:
            raise ZeroDivisionError("no way out")
        return hexswarm.Command.wait()


class ExploresElsewhere(hexswarm.Strategy):
    name = "elsewhere"

    def decide(self, view):
        return hexswarm.Command.explore(view.cell + 1)


class KeepsItsView(hexswarm.Strategy):
    name = "keeps"
    kept = None

    def reset(self, context):
        self.map = context.map

    def decide(self, view):
        if KeepsItsView.kept is None:
            KeepsItsView.kept = view.belief
        return hexswarm.Command.wait()


def test_a_failing_strategy_stops_the_run_naming_robot_tick_and_command():
    sc = hexswarm.load(PAPER)
    with pytest.raises(hexswarm.StrategyError) as e:
        hexswarm.run(sc, strategy=Raises())
    assert "robot 2 at tick 0" in str(e.value) and "ZeroDivisionError: no way out" in str(e.value)
    with pytest.raises(hexswarm.StrategyError) as e:
        hexswarm.run(sc, strategy=ExploresElsewhere(), level="motion")
    assert "robot 0 at tick 0 was told to explore a cell it is not on: explore" in str(e.value)

    class NotACommand(hexswarm.Strategy):
        def decide(self, view):
            return 42

    with pytest.raises(hexswarm.StrategyError, match="decide returned 42, not a hexswarm.Command"):
        hexswarm.run(sc, strategy=NotACommand())


def test_a_view_kept_after_its_decision_or_a_map_after_its_run_refuses_to_be_read():
    keeper = KeepsItsView()
    hexswarm.run(hexswarm.load(PAPER, overrides={"max_ticks": 3}), strategy=keeper)
    with pytest.raises(ValueError, match="valid only during the decide"):
        KeepsItsView.kept.explored(0)
    with pytest.raises(ValueError, match="valid only during the run"):
        keeper.map.neighbours(0)


def test_runs_on_python_threads_equal_serial_runs():
    sc = hexswarm.load(PAPER, overrides={"robots.count": 6})
    jobs = [("gebea", 1), ("parallel_alignment", 2), ("gebea", 3), ("frontier", 4)]
    serial = [without_profile(hexswarm.run(sc, strategy=s, seed=k).summary) for s, k in jobs]
    with ThreadPoolExecutor(2) as pool:
        threaded = list(pool.map(lambda j: without_profile(hexswarm.run(sc, strategy=j[0], seed=j[1]).summary), jobs))
    assert threaded == serial
    with ThreadPoolExecutor(2) as pool:  # a Python strategy on several threads at once
        mirrored = list(pool.map(lambda k: without_profile(hexswarm.run(sc, strategy=NearestFree(), seed=k).summary),
                                 [1, 2]))
    assert mirrored == [without_profile(hexswarm.run(sc, strategy=NearestFree(), seed=k).summary) for k in [1, 2]]


def test_a_sweep_from_python_is_the_command_lines(tmp_path):
    small = ROOT / "tests" / "sweeps" / "small.yaml"
    assert cli("sweep", small, "--out", tmp_path / "cli").returncode == 0
    table = hexswarm.sweep(small, out=tmp_path / "py")
    assert (tmp_path / "py" / "runs.csv").read_text() == (tmp_path / "cli" / "runs.csv").read_text()
    assert len(table) == 24 and list(table.columns[:6]) == ["job", "strategy", "level", "seed", "robots.count",
                                                            "map.explore_time"]
    with ThreadPoolExecutor(2) as pool:
        again = hexswarm.sweep(small, out=tmp_path / "executor", executor=pool)
    pandas.testing.assert_frame_equal(again, table)
    with ProcessPoolExecutor(2) as pool:
        hexswarm.sweep(small, out=tmp_path / "processes", executor=pool)
    assert (tmp_path / "processes" / "runs.csv").read_text() == (tmp_path / "cli" / "runs.csv").read_text()


def test_a_sweep_on_a_dask_cluster_is_the_command_lines(tmp_path):
    from dask.distributed import Client, LocalCluster

    small = ROOT / "tests" / "sweeps" / "small.yaml"
    assert cli("sweep", small, "--out", tmp_path / "cli").returncode == 0
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        hexswarm.sweep(small, out=tmp_path / "dask", executor=client)
    assert (tmp_path / "dask" / "runs.csv").read_text() == (tmp_path / "cli" / "runs.csv").read_text()


def test_keys_and_strategies_come_from_the_registry():
    keys = {k[0]: k for k in hexswarm.keys()}
    assert keys["comm.range"][1:4] == ("integer", "1", "1..64")
    assert {"gebea", "parallel_alignment", "frontier"} <= set(hexswarm.strategies())


def test_the_examples_run(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(hexswarm.__file__).parents[1]))
    done = subprocess.run([sys.executable, ROOT / "examples" / "python" / "nearest_free.py"], capture_output=True,
                          text=True, env=env)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("grid: completed") and "motion: completed" in done.stdout
    chart = tmp_path / "chart.png"
    done = subprocess.run([sys.executable, ROOT / "examples" / "python" / "compare_chart.py", chart],
                          capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    assert chart.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "gebea / parallel_alignment:" in done.stdout


def test_compare_counts_the_runs_that_did_not_complete(tmp_path):
    # max_ticks cuts some runs short: Python says so (a warning), and its table counts them as the CLI's
    # compare.json does.
    sc = hexswarm.load(PAPER, overrides={"max_ticks": 1150})
    with pytest.warns(UserWarning, match="runs did not complete"):
        cmp = hexswarm.compare(sc, strategies=["gebea", "parallel_alignment"], runs=6, threads=2)
    row = cmp.table.set_index("strategy").loc["gebea"]
    assert 0 < row["completed"] < row["runs"] == 6
    per = cmp.per_seed[cmp.per_seed.strategy == "gebea"]
    capped = [t if done else 1150 for t, done in zip(per.completion_time, per.completed)]
    assert row["restricted_mean"] == pytest.approx(sum(capped) / 6)
    out = tmp_path / "cli"
    cli("compare", PAPER, "--strategies", "gebea,parallel_alignment", "--runs", 6, "--set", "max_ticks=1150",
        "--out", out)
    assert json.loads((out / "compare.json").read_text())["strategies"] == cmp.json["strategies"]

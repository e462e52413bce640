"""python/src/run.cpp and trial_api.cpp: run() gives what `panelsim run` writes, as objects and
numpy arrays."""
import csv
import json
import math
import os
import subprocess

import numpy
import pytest

import panelsim
from conftest import SOURCE, run_cli


@pytest.fixture(scope="module")
def valve():
    """Seed 1 of the valve on the tank, from Python and from the CLI."""
    result = panelsim.run(panelsim.load_world("worlds/tank.yaml"), task="valve", seed=1)
    return result


@pytest.fixture(scope="module")
def cli_valve(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli_valve")
    r = run_cli("run", "worlds/tank.yaml", "--task", "valve", "--seed", "1", "--no-replay", "--out", out)
    assert r.returncode == 0, r.stderr
    with open(out / "trial.json") as f:
        trial = json.load(f)
    with open(out / "timeseries.csv") as f:
        rows = list(csv.reader(f))
    return trial, rows


def test_the_readme_one_liner_works_with_debians_python():
    code = ("import panelsim; r = panelsim.run(panelsim.load_world('worlds/tank.yaml'), task='valve', seed=1); "
            "print(r.success, r.timeseries['true_Slew'].shape)")
    out = subprocess.run(["/usr/bin/python3", "-c", code], cwd=SOURCE, capture_output=True, text=True, env=os.environ)
    assert out.returncode == 0, out.stderr
    success, shape = out.stdout.strip().split(" ", 1)
    assert success == "True"
    assert shape.startswith("(") and int(shape.strip("(),")) > 100


def test_the_outcome_and_phases_are_trial_json(valve, cli_valve):
    trial, _ = cli_valve
    assert valve.success is trial["success"] is True
    assert valve.seed == trial["seed"]
    assert valve.simulated_time == pytest.approx(trial["simulated_time_s"], abs=1e-9)
    assert [(t.task, t.success, t.failed_phase, t.reason) for t in valve.tasks] == \
        [(t["task"], t["success"], t["failed_phase"], t["reason"]) for t in trial["tasks"]]
    assert [(p.task, p.name, p.ok) for p in valve.phases] == [(p["task"], p["phase"], p["ok"]) for p in trial["phases"]]
    assert [p.end for p in valve.phases] == pytest.approx([p["end_s"] for p in trial["phases"]], abs=1e-9)
    assert [(e.waypoint, e.believed_error, e.target_error) for e in valve.waypoint_errors] == \
        [(e["waypoint"], pytest.approx(e["believed_error_m"], abs=1e-12), pytest.approx(e["target_error_m"], abs=1e-12))
         for e in trial["waypoint_errors"]]


def test_the_timeseries_is_timeseries_csv_as_arrays(valve, cli_valve):
    _, rows = cli_valve
    header, data = rows[0], rows[1:]
    assert list(valve.timeseries) == header
    for i, name in enumerate(header):
        column = valve.timeseries[name]
        assert len(column) == len(data), name
        if column.dtype.kind == "U":
            assert list(column) == [r[i] for r in data], name
            continue
        assert column.dtype == numpy.float64, name
        written = numpy.array([float(r[i]) if r[i] else math.nan for r in data])
        # The file rounds to at most 6 decimals; empty fields are NaN in both.
        assert numpy.array_equal(numpy.isnan(column), numpy.isnan(written)), name
        assert numpy.allclose(column[~numpy.isnan(column)], written[~numpy.isnan(written)], atol=5.1e-4 if name == "gripper_cmd" or name == "time" else 5.1e-6), name


def test_the_same_seed_gives_the_same_numbers(valve):
    again = panelsim.run(panelsim.load_world("worlds/tank.yaml"), task="valve", seed=1)
    for name, column in valve.timeseries.items():
        assert numpy.array_equal(column, again.timeseries[name], equal_nan=column.dtype.kind == "f"), name


def test_options_are_the_cli_options():
    world = panelsim.load_world()
    r = panelsim.run(world, task="valve", seed=2, vision="ideal", vkc=False, time_limit=5)
    assert not r.success
    assert r.tasks[0].reason  # out of time, said so
    assert r.timeseries["time"][-1] <= 5.0 + 1e-9


def test_bad_options_are_input_errors():
    world = panelsim.load_world()
    with pytest.raises(panelsim.InputError, match="task: 'valves' is not one of: valve, hotstab, both"):
        panelsim.run(world, task="valves")
    with pytest.raises(panelsim.InputError, match="vision.mode"):
        panelsim.run(world, vision="sonar")
    with pytest.raises(panelsim.InputError, match="time_limit: must be > 0"):
        panelsim.run(world, time_limit=0)


def test_help_answers_what_the_readme_table_does():
    doc = panelsim.run.__doc__
    for word in ("task:", "seed:", "vision:", "vkc:", "time_limit:", "timeseries", "panelsim.InputError"):
        assert word in doc
    assert "believed_object_" in panelsim.RunResult.timeseries.__doc__


def test_object_beliefs_are_trial_jsons(valve, cli_valve):
    trial, _ = cli_valve
    assert len(valve.object_beliefs) == len(trial["object_beliefs"]) > 0
    for mine, written in zip(valve.object_beliefs, trial["object_beliefs"]):
        assert mine.task == written["task"] == "valve"
        assert mine.time == pytest.approx(written["time_s"], abs=1e-9)
        assert mine.bMo.shape == (4, 4)
        assert list(mine.bMo[3]) == [0.0, 0.0, 0.0, 1.0]
        assert list(mine.bMo[:3, 3]) == pytest.approx(written["bMo"]["xyz"], abs=1e-12)


def test_the_hotstabs_peak_insertion_force_is_trial_jsons(tmp_path):
    mine = panelsim.run(panelsim.load_world("worlds/tank.yaml"), task="hotstab", seed=1)
    r = run_cli("run", "worlds/tank.yaml", "--task", "hotstab", "--seed", "1", "--no-replay", "--out", tmp_path)
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "trial.json") as f:
        written = json.load(f)["tasks"][0]
    assert mine.tasks[0].peak_insertion_force > 0
    assert mine.tasks[0].peak_insertion_force == pytest.approx(written["insertion_force_n"], abs=1e-9)

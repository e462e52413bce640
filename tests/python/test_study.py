"""python/src/study.cpp and panelsim.study: the rows `panelsim study` writes, from Python."""
import csv

import pytest

import panelsim
from conftest import SOURCE, run_cli

STUDY = SOURCE / "tests" / "python" / "valve_study.yaml"


def test_a_study_gives_the_rows_of_panelsim_study(tmp_path):
    s = panelsim.study(STUDY, trials=3, threads=2)
    r = run_cli("study", STUDY, "--trials", "3", "--threads", "1", "--out", tmp_path)
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "trials.csv") as f:
        rows = list(csv.reader(f))
    assert s.columns == rows[0]
    wall = s.columns.index("wall_time_s")
    assert [row[:wall] for row in s.text_rows] == [row[:wall] for row in rows[1:]]
    assert [row["index"] for row in s.rows] == [0, 1, 2]
    assert [row["arm.encoders.offset"] for row in s.rows] == [0, "1deg", "2deg"]
    assert all(row["valve_success"] == 1 for row in s.rows)
    assert all(row["hotstab_success"] is None for row in s.rows)  # not run


def test_rows_make_a_pandas_frame():
    s = panelsim.study(STUDY, trials=1)
    frame = s.frame()
    assert list(frame.columns) == s.columns
    assert len(frame) == 1 and frame["valve_ee_error_m"].dtype.kind == "f"


def test_a_kept_folder_refuses_a_second_run(tmp_path):
    panelsim.study(STUDY, trials=1, out=tmp_path)
    assert (tmp_path / "trials.csv").exists()
    with pytest.raises(panelsim.InputError, match="trials.csv"):
        panelsim.study(STUDY, trials=1, out=tmp_path)


def test_bad_study_input_is_located(tmp_path):
    bad = tmp_path / "study.yaml"
    bad.write_text(f"world: {SOURCE / 'worlds' / 'tank.yaml'}\ntasks: valves\n")
    with pytest.raises(panelsim.InputError, match=f"^{bad}:2: tasks: 'valves' is not one of"):
        panelsim.study(bad)
    with pytest.raises(panelsim.InputError, match="threads: must be >= 1"):
        panelsim.study(STUDY, threads=0)

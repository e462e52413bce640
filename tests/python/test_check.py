"""python/src/check.cpp: check() on a numpy array finds what `panelsim check --trajectory` finds."""
import numpy
import pytest

import panelsim
from conftest import run_cli

# The sideways sweep of tests/cli/check_test.cpp: both samples clear, the motion between them
# clips the valve's T-bar.
CLIP = numpy.array([[0, -0.041849, 1.362758, 1.247734, 1.569385],
                    [2, 0.516534, 1.356568, 1.253526, 1.572030]])


@pytest.fixture(scope="module")
def world():
    return panelsim.load_world("worlds/tank.yaml")


def test_the_rest_posture_is_clear(world):
    r = panelsim.check(world, numpy.array([[0, 0, 1.0, 1.4, 0], [1, 0, 1.0, 1.4, 0]]))
    assert r and not r.collision and r.time is None and r.samples == 2


def test_a_clip_between_samples_is_the_cli_finding(world, tmp_path):
    r = panelsim.check(world, CLIP)
    assert r.collision and not r.at_sample and r.pair.endswith("–valve") and r.depth > 0
    csv = tmp_path / "clip.csv"
    numpy.savetxt(csv, CLIP, delimiter=",", header="time,Slew,Shoulder,Elbow,JawRotate", comments="", fmt="%.6f")
    cli = run_cli("check", "--trajectory", csv)
    assert cli.returncode == 1
    assert f"collision at t = {r.time:.4f} s: {r.pair}, penetration {r.depth * 1e3:.1f} mm (between samples)" in cli.stdout


def test_columns_in_another_order_and_the_jaw(world):
    swapped = CLIP[:, [0, 2, 1, 3, 4]]
    r = panelsim.check(world, swapped, columns=["time", "Shoulder", "Slew", "Elbow", "JawRotate"])
    assert r.collision
    with_jaw = numpy.hstack([CLIP, numpy.full((2, 1), 0.3)])
    assert panelsim.check(world, with_jaw).collision


def test_bad_samples_name_the_sample_and_column(world):
    past = CLIP.copy()
    past[1, 2] = 2.5
    with pytest.raises(panelsim.InputError, match=r"^trajectory\[1\]\.Shoulder: 2.5 is past the joint's limits \[0, 1.58665\]$"):
        panelsim.check(world, past)
    back = CLIP.copy()
    back[1, 0] = -1
    with pytest.raises(panelsim.InputError, match=r"^trajectory\[1\]\.time: must increase"):
        panelsim.check(world, back)
    with pytest.raises(panelsim.InputError, match=r"trajectory\[0\]\.Elbow: must be a finite number, got nan"):
        panelsim.check(world, numpy.array([[0, 0, 1.0, numpy.nan, 0]]))
    with pytest.raises(panelsim.InputError, match=r"trajectory column Wrist: unknown joint"):
        panelsim.check(world, CLIP, columns=["time", "Slew", "Shoulder", "Elbow", "Wrist"])
    with pytest.raises(panelsim.InputError, match="must be a 2-D array"):
        panelsim.check(world, CLIP[0])

"""python/src/world.cpp and world_handle.cpp: load_world, its overrides and World's fields."""
import os

import pytest

import panelsim
from conftest import SOURCE, run_cli


def test_the_default_world_is_the_tank():
    w = panelsim.load_world()
    assert w.file.name == "tank.yaml"
    assert w.joints == ["Slew", "Shoulder", "Elbow", "JawRotate"]


def test_a_shipped_world_is_found_from_any_folder(tmp_path):
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        w = panelsim.load_world("worlds/harbour.yaml")
    finally:
        os.chdir(cwd)
    assert w.file == SOURCE / "worlds" / "harbour.yaml"


def test_overrides_take_python_values_as_the_cli_takes_text():
    w = panelsim.load_world("worlds/tank.yaml", set={"physics.capture_radius": 0.02, "controller.visual_kinematic_controller": False,
                                                     "arm.encoders.offset": "2deg", "tasks.hotstab.initial_posture": {1: 0.6}})
    assert w.overrides == {"physics.capture_radius": "0.02", "controller.visual_kinematic_controller": "false",
                           "arm.encoders.offset": "2deg", "tasks.hotstab.initial_posture": "{1: 0.6}"}


def test_a_bad_override_is_the_cli_message():
    with pytest.raises(panelsim.InputError) as e:
        panelsim.load_world("worlds/tank.yaml", set={"panel.valve.breakaway_torque": -1})
    cli = run_cli("info", "worlds/tank.yaml", "--set", "panel.valve.breakaway_torque=-1")
    assert cli.returncode == 2
    assert cli.stderr.strip() == "panelsim: " + str(e.value).replace(str(SOURCE / "worlds/tank.yaml"), "worlds/tank.yaml")


def test_an_unknown_key_is_refused_as_the_cli_refuses_it():
    with pytest.raises(panelsim.InputError, match=r"^override no.such.key=1: no: unknown key \(known here: arm, ") as e:
        panelsim.load_world(set={"no.such.key": 1})
    cli = run_cli("info", "--set", "no.such.key=1")
    assert cli.returncode == 2
    assert cli.stderr.strip() == "panelsim: " + str(e.value)

"""python/src/errors.cpp: bad input is panelsim.InputError, a ValueError, with the located message."""
import pytest

import panelsim
from conftest import SOURCE


def test_input_error_is_a_value_error():
    assert issubclass(panelsim.InputError, ValueError)


def test_a_bad_world_file_gives_its_file_line_and_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\npanel:\n  valve:\n    breakaway_torque: -1\n")
    with pytest.raises(panelsim.InputError) as e:
        panelsim.load_world(bad)
    assert str(e.value).startswith(f"{bad}:4: panel.valve.breakaway_torque: must be >= 0")

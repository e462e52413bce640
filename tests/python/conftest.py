"""Shared by the binding tests: the source tree, the built `panelsim` binary (CTest passes it in
PANELSIM_BINARY) and a way to run it."""
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]


def panelsim_binary():
    binary = os.environ.get("PANELSIM_BINARY")
    if not binary:
        pytest.skip("PANELSIM_BINARY is not set (CTest sets it)")
    return binary


def run_cli(*args, cwd=SOURCE):
    """Runs the built panelsim with args; returns the CompletedProcess (text output)."""
    return subprocess.run([panelsim_binary(), *map(str, args)], cwd=cwd, capture_output=True, text=True)

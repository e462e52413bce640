"""README.md's "Use it from Python" examples run as written, and its "Use it from C++" examples are
examples/run_valve and examples/own_controller word for word (which the CTest install_examples
builds and runs)."""
import os
import re
import subprocess

from conftest import SOURCE

README = (SOURCE / "README.md").read_text()


def block(section, language, n=0):
    """The n-th (from 0) ```language block of the README's section."""
    start = README.index(f"\n## {section}\n")
    end = README.find("\n## ", start + 1)
    found = re.findall(rf"```{language}\n(.*?)```", README[start:end], re.S)
    assert len(found) > n, f"no {language} block {n} in {section}"
    return found[n]


def test_the_python_example_runs():
    out = subprocess.run(["/usr/bin/python3", "-c", block("Use it from Python", "python")], cwd=SOURCE, capture_output=True, text=True,
                         env=os.environ)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0].startswith("True ")
    assert "collision at t = " in out.stdout and "–valve>" in out.stdout
    assert "panel.valve.breakaway_torque: must be >= 0" in lines[-1]


def test_the_stepping_example_runs():
    out = subprocess.run(["/usr/bin/python3", "-c", block("Use it from Python", "python", 1)], cwd=SOURCE, capture_output=True, text=True,
                         env=os.environ)
    assert out.returncode == 0, out.stderr
    first, last = out.stdout.splitlines()[0], out.stdout.splitlines()[-1]
    assert first.startswith("5.0 ")
    assert last.startswith("True [('valve', '')] peak wrist current ")


def test_the_own_servo_example_runs():
    out = subprocess.run(["/usr/bin/python3", "-c", block("Use it from Python", "python", 2)], cwd=SOURCE, capture_output=True, text=True,
                         env=os.environ)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("True [('turn_right', ")


def test_the_cpp_examples_are_the_examples():
    assert block("Use it from C++", "cpp", 1) == (SOURCE / "examples" / "own_controller" / "own_controller.cpp").read_text()
    assert block("Use it from C++", "cmake") == (SOURCE / "examples" / "run_valve" / "CMakeLists.txt").read_text()
    assert block("Use it from C++", "cpp") == (SOURCE / "examples" / "run_valve" / "run_valve.cpp").read_text()

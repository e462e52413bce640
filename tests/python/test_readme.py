"""README.md's "Use it from Python" example runs as written, and its "Use it from C++" example is
examples/run_valve word for word (which the CTest install_examples builds and runs)."""
import os
import re
import subprocess

from conftest import SOURCE

README = (SOURCE / "README.md").read_text()


def block(section, language):
    """The first ```language block of the README's section."""
    start = README.index(f"\n## {section}\n")
    end = README.find("\n## ", start + 1)
    found = re.search(rf"```{language}\n(.*?)```", README[start:end], re.S)
    assert found, f"no {language} block in {section}"
    return found.group(1)


def test_the_python_example_runs():
    out = subprocess.run(["/usr/bin/python3", "-c", block("Use it from Python", "python")], cwd=SOURCE, capture_output=True, text=True,
                         env=os.environ)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0].startswith("True ")
    assert "collision at t = " in out.stdout and "–valve>" in out.stdout
    assert "panel.valve.breakaway_torque: must be >= 0" in lines[-1]


def test_the_cpp_example_is_examples_run_valve():
    assert block("Use it from C++", "cmake") == (SOURCE / "examples" / "run_valve" / "CMakeLists.txt").read_text()
    assert block("Use it from C++", "cpp") == (SOURCE / "examples" / "run_valve" / "run_valve.cpp").read_text()

"""panelsim from Python: an ARM5E arm on a docked Girona 500 opening a valve and plugging a
hot-stab connector, simulated with Bullet, ArUco on rendered frames, OMPL on FCL.

    import panelsim
    world = panelsim.load_world('worlds/tank.yaml', set={'arm.encoders.offset': '2deg'})
    r = panelsim.run(world, task='valve', seed=1)
    r.success, r.phases, r.timeseries['true_Slew']   # numpy arrays by column
    t = panelsim.Trial(world, task='valve', seed=1)  # the same trial, stepped
    while t.step(): t.measurements['encoders'], t.truth['q']
    s = panelsim.study('results/miscalibration/study.yaml', trials=4, threads=2)
    s.frame()                                        # a pandas DataFrame of trials.csv's rows

Errors in the input raise panelsim.InputError (a ValueError) with the located message.
"""
import os
import shutil
import tempfile

from ._panelsim import (CheckResult, Contact, InputError, Phase, RunResult, TaskOutcome, Trial, World,
                        WaypointError, check, load_world, run, _study)

InputError.__module__ = "panelsim"  # shown as panelsim.InputError in tracebacks

__all__ = ["World", "RunResult", "Trial", "TaskOutcome", "Phase", "WaypointError", "Contact", "CheckResult",
           "StudyResult", "InputError", "load_world", "run", "study", "check"]


def _value(text):
    """A trials.csv field as a Python value: None when empty, else an int, a float or the text."""
    if text == "":
        return None
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


class StudyResult:
    """A study's trials: `columns` and `rows` (a dict per trial, by trials.csv's columns, in index
    order; numbers as int or float, empty fields as None, levels such as '2deg' as written);
    `text_rows`, the same fields as the text trials.csv holds; frame(), a pandas DataFrame."""

    def __init__(self, columns, text_rows):
        self.columns = list(columns)
        self.text_rows = [list(r) for r in text_rows]
        self.rows = [dict(zip(self.columns, map(_value, r))) for r in self.text_rows]

    def frame(self):
        """The rows as a pandas DataFrame (needs pandas: Debian's python3-pandas)."""
        import pandas
        return pandas.DataFrame(self.rows, columns=self.columns)

    def __len__(self):
        return len(self.rows)

    def __repr__(self):
        return "<panelsim.StudyResult %d trials>" % len(self.rows)


def study(path, trials=None, threads=1, out=None, progress=False):
    """Runs a Monte Carlo study as `panelsim study` does and returns a StudyResult.

    path:     the study file (README, "The study file").
    trials:   how many trials (default: the file's `trials`); keep it a multiple of a levels grid.
    threads:  trials at once, each in a process of its own (default 1); the rows are the same for
              any count.
    out:      a folder to keep trials.csv and study.json in (an existing trials.csv is refused);
              default: a temporary folder, removed afterwards.
    progress: a progress line on stderr.

    Each row is the row `panelsim study PATH --trials N` writes for that trial (the wall time
    aside). Bad input raises panelsim.InputError."""
    keep = out is not None
    folder = os.fspath(out) if keep else tempfile.mkdtemp(prefix="panelsim-study-")
    try:
        columns, rows = _study(os.fspath(path), -1 if trials is None else int(trials), int(threads), folder, bool(progress))
    finally:
        if not keep:
            shutil.rmtree(folder, ignore_errors=True)
    return StudyResult(columns, rows)

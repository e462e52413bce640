"""python/src/trial.cpp: panelsim.Trial, stepped, is the trial panelsim.run runs; its look at each
tick (measurements, commands, truth) as numpy arrays."""
import math

import numpy
import pytest

import panelsim


@pytest.fixture(scope="module")
def world():
    return panelsim.load_world("worlds/tank.yaml")


def test_stepped_to_its_end_it_is_the_run(world):
    whole = panelsim.run(world, task="valve", seed=1)
    t = panelsim.Trial(world, task="valve", seed=1)
    assert (t.time, t.done, t.outcome) == (0.0, False, [])
    ticks = 0
    while t.step():
        ticks += 1
    assert t.done and t.success is whole.success is True
    assert t.time == whole.simulated_time
    assert ticks * t.control_period == pytest.approx(whole.simulated_time, abs=1e-6)  # a step is a tick
    assert [(p.name, p.start, p.end, p.ok) for p in t.phases] == [(p.name, p.start, p.end, p.ok) for p in whole.phases]
    assert [(o.task, o.success, o.duration) for o in t.outcome] == [(o.task, o.success, o.duration) for o in whole.tasks]
    assert [e.believed_error for e in t.waypoint_errors] == [e.believed_error for e in whole.waypoint_errors]


def test_run_until_lands_on_the_first_tick_at_or_after_it(world):
    t = panelsim.Trial(world, task="valve", seed=1)
    t.run_until(1.234)
    assert 1.234 <= t.time < 1.234 + t.control_period
    t.run_until(1.0)  # earlier: nothing
    assert 1.234 <= t.time < 1.234 + t.control_period
    assert not t.done and t.phases[0].name == "initialise"


def test_step_after_the_end_does_nothing(world):
    t = panelsim.Trial(world, task="valve", seed=1, time_limit=3.0)
    t.run()
    assert t.done and not t.success
    end, phases = t.time, len(t.phases)
    assert t.step() is False
    t.run_until(end + 5.0)
    assert (t.time, len(t.phases)) == (end, phases)
    assert "simulated-time limit (3 s)" in t.outcome[0].reason


def test_each_tick_shows_the_robots_measurements_and_commands_beside_the_truth():
    w = panelsim.load_world("worlds/tank.yaml", set={"arm.encoders.offset": "5deg"})
    t = panelsim.Trial(w, task="valve", seed=1)
    frames = 0
    for _ in range(40):
        assert t.step()
        m, c, truth = t.measurements, t.commands, t.truth
        assert isinstance(m["encoders"], numpy.ndarray) and m["encoders"].shape == (4,)
        assert m["currents"].shape == c["joint_velocity"].shape == truth["q"].shape == (4,)
        assert m["time"] == pytest.approx(truth["time"], abs=1e-9) == pytest.approx(t.time, abs=1e-9)
        # The encoders read 5 degrees over the truth: the measurements are the sensors', not the truth.
        assert numpy.allclose(m["encoders"] - truth["q"], math.radians(5), atol=0.01)
        frames += m["new_frame"]
        for d in m["detections"]:
            assert d["cMm"].shape == (4, 4)
    assert frames >= 4  # the camera at 10 Hz over 0.8 s


def test_bad_input_and_the_docstrings():
    with pytest.raises(panelsim.InputError, match="task"):
        panelsim.Trial(panelsim.load_world(), task="door")
    with pytest.raises(panelsim.InputError, match="time_limit"):
        panelsim.Trial(panelsim.load_world(), time_limit=0)
    for name in ("step", "run_until", "run", "measurements", "commands", "truth", "phases", "outcome", "done", "time"):
        assert getattr(panelsim.Trial, name).__doc__, name
    assert "run_until" in panelsim.Trial.__doc__


def test_the_papers_flow_as_on_the_cli(world):
    t = panelsim.Trial(world, task="valve", seed=1, flow="paper")
    t.run()
    names = [p.name for p in t.phases]
    assert "plan_approach" not in names and "reach_pre_manipulation" in names  # the paper's direct approach
    with pytest.raises(panelsim.InputError, match="flow: 'papers' is not one of: project, paper"):
        panelsim.Trial(world, flow="papers")
    with pytest.raises(panelsim.InputError, match="flow"):
        panelsim.run(world, flow="papers")

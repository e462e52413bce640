"""python/src/servo.cpp: a servo written in Python in place of the robot's Cartesian one, in
panelsim.Trial and panelsim.run, on the robot's model of its arm (World.robot_tip_pose and
robot_tip_jacobian, in python/src/world_handle.cpp)."""
import numpy
import pytest

import panelsim


@pytest.fixture(scope="module")
def world():
    return panelsim.load_world("worlds/tank.yaml")


class ConstantSpeedServo:
    """Resolved rate at a constant Cartesian speed (examples/own_controller in Python): damped least
    squares on the Jacobian's position rows plus the wrist roll as a fourth row."""

    SPEED, GAIN, DAMPING, MAX_JOINT_SPEED = 0.05, 1.0, 0.02, 0.5  # m/s, 1/s, m, rad/s

    def __init__(self, world):
        self.world = world
        self.calls = 0

    def __call__(self, q, target, wrist_roll):
        self.calls += 1
        assert q.shape == (len(self.world.joints),) and target.shape == (3,)
        n = len(q)
        A = numpy.zeros((4, n))
        A[:3] = self.world.robot_tip_jacobian(q)[:3]
        A[3, n - 1] = 1.0
        error = target - self.world.robot_tip_pose(q)[:3, 3]
        v = numpy.append(error * min(self.GAIN, self.SPEED / max(numpy.linalg.norm(error), 1e-9)), self.GAIN * (wrist_roll - q[n - 1]))
        qdot = A.T @ numpy.linalg.solve(A @ A.T + self.DAMPING**2 * numpy.eye(4), v)
        return qdot * min(1.0, self.MAX_JOINT_SPEED / max(numpy.abs(qdot).max(), 1e-9))


def test_a_python_servo_opens_and_closes_the_valve_and_is_the_robots(world):
    servo = ConstantSpeedServo(world)
    t = panelsim.Trial(world, task="valve", seed=1, servo=servo)
    t.run()
    assert t.success, [(o.task, o.failed_phase, o.reason) for o in t.outcome]
    assert servo.calls > 100
    # Run in one go, the same servo gives the same trial; the robot's own servo another one.
    again = panelsim.run(world, task="valve", seed=1, servo=ConstantSpeedServo(world))
    assert [(p.name, p.end) for p in again.phases] == [(p.name, p.end) for p in t.phases]
    own = panelsim.run(world, task="valve", seed=1)
    assert [p.end for p in own.phases] != [p.end for p in t.phases]


def test_what_the_servo_raises_or_returns_wrong_ends_the_trial_and_is_raised(world):
    class Broken(Exception):
        pass

    def raises(q, target, wrist_roll):
        raise Broken("my servo")

    with pytest.raises(Broken, match="my servo"):
        panelsim.Trial(world, task="valve", seed=1, servo=raises).run()
    with pytest.raises(ValueError, match="the arm servo gave 3 joint velocities for an arm of 4 joints"):
        panelsim.run(world, task="valve", seed=1, servo=lambda q, target, roll: [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="an array of 2 dimensions"):
        panelsim.run(world, task="valve", seed=1, servo=lambda q, target, roll: numpy.zeros((2, 2)))
    with pytest.raises(panelsim.InputError, match="servo: must be callable"):
        panelsim.Trial(world, task="valve", servo=42)


def test_the_robots_jacobian_is_the_derivative_of_its_tip_pose(world):
    q = numpy.array([0.1, 0.9, 1.2, -0.3])
    J = world.robot_tip_jacobian(q)
    assert J.shape == (6, 4)
    h = 1e-6
    for i in range(4):
        dq = numpy.zeros(4)
        dq[i] = h
        numeric = (world.robot_tip_pose(q + dq)[:3, 3] - world.robot_tip_pose(q - dq)[:3, 3]) / (2 * h)
        assert numpy.allclose(J[:3, i], numeric, atol=1e-6), i
    with pytest.raises(panelsim.InputError, match="q: 3 values for an arm of 4 joints"):
        world.robot_tip_pose([0.0, 0.0, 0.0])


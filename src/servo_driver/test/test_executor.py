from __future__ import annotations

import numpy as np
import pytest

from dance_description import load_robot
from servo_driver.errors import TrajectoryRejected
from servo_driver.executor import TrajectoryExecutor
from servo_driver.trajectory import Trajectory

JOINTS = load_robot().joints
TICK = 2 * np.pi / 4096  # one XM430 encoder tick


def ramp(joint: str, to: float, start: float = 0.0, seconds: float = 1.0) -> Trajectory:
    return Trajectory((joint,), np.array([0.0, seconds]), np.array([[JOINTS.rest[JOINTS.index(joint)]], [to]]), start_time=start)


@pytest.mark.parametrize("trajectory,reason", [
    (Trajectory(("l_wrist",), np.array([0.1]), np.array([[0.0]])), "unknown joints l_wrist"),
    (Trajectory(("l_elbow",), np.array([0.1, 0.2]), np.array([[0.5], [np.nan]])), "not finite"),
    (Trajectory(("l_elbow",), np.array([0.2, 0.1]), np.array([[0.5], [0.6]])), "strictly increasing"),
    (Trajectory(("l_elbow",), np.array([0.1]), np.array([[3.0]])), "outside joint limits: l_elbow"),
    (Trajectory(("l_elbow",), np.zeros(0), np.zeros((0, 1))), "at least one point"),
])
def test_bad_trajectories_are_rejected_and_the_pose_is_kept(trajectory: Trajectory, reason: str) -> None:
    executor = TrajectoryExecutor(JOINTS, 100.0)
    before = executor.command
    with pytest.raises(TrajectoryRejected, match=reason):
        executor.submit(trajectory, now=0.0)
    assert np.allclose(executor.step(0.01), before)


def test_start_stamp_interpolation_and_hold() -> None:
    executor = TrajectoryExecutor(JOINTS, 100.0)
    elbow = JOINTS.index("l_elbow")
    executor.submit(ramp("l_elbow", 1.5, start=1.0), now=0.0)
    assert executor.step(0.5)[elbow] == pytest.approx(JOINTS.rest[elbow]), "nothing moves before the start stamp"
    for tick in range(51, 300):
        command = executor.step(tick * 0.01)
    assert command[elbow] == pytest.approx(1.5, abs=1e-6), "the last pose is held"
    assert not executor.busy


def test_a_new_trajectory_replaces_the_running_one_without_a_jump() -> None:
    executor = TrajectoryExecutor(JOINTS, 100.0)
    elbow = JOINTS.index("l_elbow")
    executor.submit(ramp("l_elbow", 2.0, seconds=2.0), now=0.0)
    for tick in range(1, 100):
        executor.step(tick * 0.01)
    midway = executor.command[elbow]
    executor.submit(Trajectory(("l_elbow",), np.array([0.5]), np.array([[0.2]])), now=1.0)
    step = executor.step(1.01)[elbow] - midway
    assert abs(step) <= JOINTS.velocity_limit[elbow] * 0.01 + 1e-12
    for tick in range(102, 300):
        executor.step(tick * 0.01)
    assert executor.command[elbow] == pytest.approx(0.2, abs=1e-6)


def test_stop_holds_the_current_pose_and_stalls_are_counted() -> None:
    executor = TrajectoryExecutor(JOINTS, 100.0)
    executor.submit(ramp("l_elbow", 2.0, seconds=2.0), now=0.0)
    for tick in range(1, 50):
        executor.step(tick * 0.01)
    executor.step(1.0)
    assert executor.state.watchdog_trips == 1
    elbow = JOINTS.index("l_elbow")
    speed = executor.safety.velocity[elbow]
    at_stop = executor.command[elbow]
    executor.stop()
    trail = [executor.step(1.0 + k * 0.01)[elbow] for k in range(1, 60)]
    assert trail[-1] == pytest.approx(trail[-10]), "it comes to rest and holds"
    assert abs(trail[-1] - at_stop) <= speed**2 / (2 * JOINTS.acceleration_limit[elbow]) + 0.02
    assert np.all(np.diff(trail) >= -TICK), "braking does not reverse by more than one encoder tick"


def test_a_trajectory_that_starts_later_replaces_only_the_tail() -> None:
    """The running trajectory is danced until the next one's start stamp, then the next one."""
    executor = TrajectoryExecutor(JOINTS, 100.0)
    elbow = JOINTS.index("l_elbow")
    rest = JOINTS.rest[elbow]
    executor.submit(Trajectory(("l_elbow",), np.array([0.0, 4.0]), np.array([[rest], [rest + 1.2]])), now=0.0)
    for tick in range(1, 101):
        executor.step(tick * 0.01)
    executor.submit(Trajectory(("l_elbow",), np.array([0.0, 1.0]), np.array([[rest + 0.45], [rest]]), start_time=1.5), now=1.0)
    commands = [executor.step(tick * 0.01)[elbow] for tick in range(101, 300)]
    before = commands[: 49]  # up to t = 1.49 s: still the first ramp, 0.3 rad/s
    assert np.allclose(np.diff(before), 0.003, atol=1e-6), "the running trajectory goes on until the next one starts"
    assert commands[49] == pytest.approx(rest + 0.45, abs=0.01) and commands[-1] == pytest.approx(rest, abs=1e-6)
    assert not executor.busy
    executor.submit(ramp("l_elbow", rest + 1.0, start=5.0), now=3.0)  # nothing running: it holds its first point
    assert executor.busy and executor.step(3.01)[elbow] == pytest.approx(rest, abs=1e-6)

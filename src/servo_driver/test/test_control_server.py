"""The served control loop, in this process (the nodes run it in a process of their own): its
pacing on a simulator, its reports, and its rules for requests."""

from __future__ import annotations

import re
import time
from typing import Any

import numpy as np
import pytest

from dance_description import load_robot
from servo_driver.backend import Fault
from servo_driver.control_server import ControlServer, Event, TickReport
from servo_driver.dummy_backend import DummyBackend
from servo_driver.errors import BackendError, TrajectoryRejected
from servo_driver.mujoco_backend import MujocoBackend
from servo_driver.trajectory import Trajectory

ROBOT = load_robot()
JOINTS = ROBOT.joints
ARM = JOINTS.index("r_shoulder_pitch")


def raise_arm(by: float, seconds: float = 1.0) -> Trajectory:
    raised = JOINTS.rest.copy()
    raised[ARM] += by
    return Trajectory(JOINTS.names, np.array([0.0, seconds]), np.array([JOINTS.rest, raised]))


def test_a_late_tick_in_simulation_moves_the_robot_as_the_trajectory_says() -> None:
    """mujoco_sim on a loaded machine: a control tick 0.3 s late runs the periods it missed, so
    simulated time stays on the clock the dance is timed on and the arm follows the trajectory
    instead of jumping as far as the speed limit allows."""
    backend = MujocoBackend(robot=ROBOT)
    backend.connect()
    goals: list[np.ndarray] = []
    write = backend.write_goals
    backend.write_goals = lambda positions: (goals.append(positions.copy()), write(positions))[1]  # type: ignore[method-assign]
    reports: list[Any] = []
    server = ControlServer(backend, ROBOT, 100.0, reports.append, paced=False)
    server.activate()
    try:
        server.submit(raise_arm(0.6))
        wall, simulated = server.now(), backend.now()
        server.tick()
        time.sleep(0.3)
        server.tick()
        for _ in range(20):
            time.sleep(0.01)
            server.tick()
        assert abs((backend.now() - simulated) - (server.now() - wall)) < 0.03, "simulated time kept to the clock"
        steps = np.abs(np.diff([g[ARM] for g in goals]))
        assert len(goals) > 45 and steps.max() < 0.015, f"the arm's goal moved {steps.max():.3f} rad in one period"
        assert backend.read_states().position[ARM] - JOINTS.rest[ARM] > 0.12, "the arm rose with the trajectory"
        late = [r.message for r in reports if isinstance(r, Event)]
        assert len(late) == 1 and re.fullmatch(r"control tick late: (29|30|31) periods of physics made up", late[0]), late
        ticks = [r for r in reports if isinstance(r, TickReport)]
        assert len(ticks) == 22 and ticks[-1].backend_time == pytest.approx(backend.now()), "one report a tick, after its physics"
    finally:
        server.close()


def test_a_control_tick_that_raises_is_reported_and_the_loop_goes_on() -> None:
    """An unexpected error in one tick (not a backend fault, which the loop handles) is reported,
    and the next ticks read and command the robot as before: the loop's thread does not die with it."""
    backend = DummyBackend(ROBOT)
    backend.connect()
    reads = backend.read_states
    count = {"reads": 0, "writes": 0}

    def read() -> Any:
        count["reads"] += 1
        if count["reads"] == 5:
            raise RuntimeError("a bug in one tick")
        return reads()

    write = backend.write_goals
    backend.read_states = read  # type: ignore[method-assign]
    backend.write_goals = lambda positions: (count.__setitem__("writes", count["writes"] + 1), write(positions))[1]  # type: ignore[method-assign]
    reports: list[Any] = []
    server = ControlServer(backend, ROBOT, 100.0, reports.append)
    server.activate()
    try:
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and count["writes"] < 30:
            time.sleep(0.05)
        assert count["reads"] > 5 and count["writes"] >= 30, f"the loop stopped after the error: {count}"
    finally:
        server.close()
    assert Event("error", "control tick failed: RuntimeError: a bug in one tick") in reports


def test_requests_follow_the_loops_rules() -> None:
    """Before activation every request names why it is refused; after a fatal fault trajectories
    are refused; the status says what a goal needs to know; deactivation moves to rest first."""
    backend = DummyBackend(ROBOT, fail_after=None)
    backend.connect()
    server = ControlServer(backend, ROBOT, 100.0, lambda report: None, paced=False)
    with pytest.raises(BackendError, match="not running"):
        server.submit(raise_arm(0.2))
    server.activate()
    goal = server.submit(raise_arm(0.2, seconds=0.2))
    assert server.status().generation == goal.generation and server.status().busy
    for _ in range(40):
        server.tick()
        time.sleep(0.01)
    status = server.status()
    assert not status.busy and goal.outcome(status, server.now()) is not None
    assert abs(backend.read_states().position[ARM] - (JOINTS.rest[ARM] + 0.2)) < 0.02
    assert server.deactivate(rest=True) == [] and not backend.torque, "torque off at rest"
    assert np.allclose(backend.read_states().position, JOINTS.rest, atol=1e-6)

    server.activate()
    backend.report_fault(Fault("bus", "communication", "cable pulled", fatal=True))
    server.tick()
    assert server.status().stopped and server.status().last_message == "cable pulled"
    with pytest.raises(TrajectoryRejected, match="stopped after a fault"):
        server.submit(raise_arm(0.1))
    server.close()

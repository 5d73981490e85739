"""The shared control-loop rules (a stand-in backend is enough at this level)."""

from __future__ import annotations

import numpy as np

from dance_description import load_robot
from servo_driver.backend import Backend, BackendError, JointStates
from servo_driver.controller import ControlLoop, execute
from servo_driver.executor import TrajectoryExecutor
from servo_driver.trajectory import Trajectory

ROBOT = load_robot()
JOINTS = ROBOT.joints


class StandIn(Backend):
    simulated = True

    def __init__(self, fail_after: int | None = None) -> None:
        self.joint_names = JOINTS.names
        self.t, self.writes, self.fail_after, self.torque = 0.0, 0, fail_after, True
        self.position = JOINTS.rest.copy()

    def connect(self) -> None: ...
    def configure(self) -> None: ...

    def set_torque(self, enabled: bool) -> None:
        self.torque = enabled

    def write_goals(self, positions: np.ndarray) -> None:
        if self.fail_after is not None and self.writes >= self.fail_after:
            raise BackendError("stand-in bus: unplugged")
        self.writes += 1
        self.position = positions.copy()

    def read_states(self) -> JointStates:
        return JointStates(self.position.copy(), np.zeros(len(JOINTS.names)), np.zeros(len(JOINTS.names)), self.t)

    def now(self) -> float:
        return self.t

    def wait_until(self, t: float) -> None:
        self.t = max(self.t, t)


def test_a_backend_error_stops_execution_with_a_fatal_fault() -> None:
    backend = StandIn(fail_after=10)
    trajectory = Trajectory(JOINTS.names, np.array([0.0, 2.0]), np.array([JOINTS.rest, JOINTS.rest]))
    log = execute(backend, TrajectoryExecutor(JOINTS, 100.0), trajectory)
    assert backend.writes == 10 and len(log.times) == 10
    assert log.faults and log.faults[-1].fatal and "unplugged" in log.faults[-1].message


def test_torque_goes_off_only_once_the_rest_pose_is_reached() -> None:
    backend = StandIn()
    start = JOINTS.rest.copy()
    start[JOINTS.index("l_elbow")] = 1.5
    backend.position = start.copy()
    executor = TrajectoryExecutor(JOINTS, 100.0, initial=start)
    loop = ControlLoop(backend, executor)
    loop.torque_off_at_rest(ROBOT, 0.0)
    tick = 0
    while backend.torque:
        loop.tick(tick * 0.01)
        tick += 1
        assert tick < 1000
    assert np.allclose(backend.position, JOINTS.rest, atol=1e-6)
    assert tick * 0.01 >= (1.5 - JOINTS.rest[JOINTS.index("l_elbow")]) / 0.4 - 1e-9, "the move was slow"

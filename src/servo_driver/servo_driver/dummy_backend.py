"""The dummy backend: ideal servos that reach each goal within one control period, on a clock
of their own (dynamixel_hardware's "dummy" hardware). For running the executor and the nodes
without hardware or physics, and as the test stand-in: ``fail_after`` makes its bus fail after
that many goal writes, ``lose`` loses the connection until ``recover``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from dance_description import RobotDescription, load_robot
from servo_driver.backend import Backend, Fault, JointStates, ServoStatus
from servo_driver.errors import BackendError


@dataclass
class DummyBackend(Backend):
    robot: RobotDescription | None = None
    fail_after: int | None = None  # goal writes before the bus fails (a BackendError)
    name: ClassVar[str] = "dummy"
    simulated: ClassVar[bool] = True

    def __post_init__(self) -> None:
        robot = self.robot or load_robot()
        Backend.__init__(self, robot.joints.names)
        self.robot = robot
        self.t = 0.0
        self.writes = 0
        self.torque = False
        self.connected = False
        self._lost = False
        self.position = robot.joints.rest.copy()
        self._velocity = np.zeros(len(self.joint_names))

    def connect(self) -> None:
        self.connected = True

    def configure(self) -> None:
        if not self.connected:
            raise BackendError("dummy backend: configure() before connect()")

    def set_torque(self, enabled: bool) -> None:
        self.torque = enabled

    def write_goals(self, positions: np.ndarray) -> None:
        if self._lost:
            raise BackendError("dummy bus: lost; not commanding")
        if self.fail_after is not None and self.writes >= self.fail_after:
            raise BackendError("dummy bus: unplugged")
        goal = self.check_goals(positions)
        self.writes += 1
        if self.torque:
            self._velocity = goal - self.position
            self.position = goal.copy()

    def read_states(self) -> JointStates:
        n = len(self.joint_names)
        return JointStates(self.position.copy(), self._velocity.copy(), np.zeros(n), self.t)

    def now(self) -> float:
        return self.t

    def wait_until(self, t: float) -> None:
        self.t = max(self.t, t)

    def step(self, dt: float) -> None:
        self.t += dt

    @property
    def lost(self) -> bool:
        return self._lost

    def lose(self, why: str = "cable pulled") -> None:
        """The connection goes: a fatal fault, then writes fail until ``recover``."""
        self._lost = True
        self.report_fault(Fault("bus", "communication", f"dummy bus: {why}; commanding stopped", fatal=True))

    def recover(self) -> bool:
        self._lost = False
        return True

    def health(self) -> list[ServoStatus]:
        return [ServoStatus(joint=n, temperature=30.0, voltage=12.0) for n in self.joint_names]

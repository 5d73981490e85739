"""The one driver interface, in the manner of dynamixel_hardware: every backend (the Dynamixel
servos, the MuJoCo twin, the ideal dummy) implements it, and its callers use nothing else.

Life cycle: ``connect`` opens the device or loads the model, ``configure`` sets the servos up
(torque stays as it is), ``close`` lets go. A control period: ``read_states``, then
``write_goals``; ``set_torque`` between them. Time: ``now`` is the backend's clock;
``wait_until(t)`` lets time pass to ``t`` (a sleep on hardware, physics steps in a simulator);
``step(dt)`` advances a simulator's own time by ``dt`` when the caller paces the loop itself (a
ROS timer) and does nothing on hardware, whose time passes by itself (``simulated`` says which).
What went wrong:
``faults`` returns, once, what the backend noticed (``report_fault``); ``lost`` says the
connection is gone, ``recover`` tries to bring it back. ``health`` gives each joint's servo
state for /diagnostics, ``balance`` the fall and slide watch of a backend that has one, and
``scene`` what there is to render. Every method that is not abstract has a default that is
right for a backend without the capability.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from servo_driver.errors import BackendError


@dataclass
class JointStates:
    position: np.ndarray  # rad
    velocity: np.ndarray  # rad/s
    effort: np.ndarray  # N m
    stamp: float  # s on the backend's clock


@dataclass
class Fault:
    """Something the backend noticed: a servo's error bits, lost communication, a fall."""

    source: str  # joint name, "bus", "robot"
    kind: str  # "communication", "overheating", "overload", "input_voltage", "fall", "foot_slide", ...
    message: str
    fatal: bool = False


@dataclass
class ServoStatus:
    """Per-joint health for /diagnostics."""

    joint: str
    temperature: float = float("nan")  # deg C
    voltage: float = float("nan")  # V
    error_bits: int = 0
    communication_errors: int = 0
    extra: dict[str, str] = field(default_factory=dict)


@dataclass
class BalanceReport:
    """What a simulated robot's balance watch saw over a run."""

    fell: bool = False
    fall_time: float | None = None
    min_torso_height: float = float("inf")
    max_tilt: float = 0.0  # rad
    max_foot_slide: float = 0.0  # m
    standing_height: float = 0.0


class Backend(abc.ABC):
    """What the executor needs of a robot: goals in, states out, time, faults and health.

    A subclass calls ``Backend.__init__(self, joint_names)`` (a dataclass: in ``__post_init__``).
    """

    name: ClassVar[str] = "backend"  # what reports call it: "dynamixel", "mujoco", "dummy"
    simulated: ClassVar[bool] = False  # its time passes only in ``step``: a late tick's periods can be made up

    def __init__(self, joint_names: tuple[str, ...]) -> None:
        self.joint_names = tuple(joint_names)
        self._faults: list[Fault] = []

    # -- life cycle --
    @abc.abstractmethod
    def connect(self) -> None:
        """Open the device or load the model. Raises BackendError naming what failed."""

    @abc.abstractmethod
    def configure(self) -> None:
        """Set the servos up for position control. Raises BackendError naming the servos that failed."""

    def close(self) -> None:  # noqa: B027 - a backend without resources has nothing to release
        """Let go of the device (idempotent). Default: nothing to release."""

    # -- the control period --
    @abc.abstractmethod
    def set_torque(self, enabled: bool) -> None: ...

    @abc.abstractmethod
    def write_goals(self, positions: np.ndarray) -> None:
        """Goal positions (rad, in ``joint_names`` order). Raises BackendError when nothing can be sent."""

    @abc.abstractmethod
    def read_states(self) -> JointStates: ...

    # -- time --
    @abc.abstractmethod
    def now(self) -> float:
        """Seconds on the backend's clock (simulated time for a simulator)."""

    @abc.abstractmethod
    def wait_until(self, t: float) -> None:
        """Let time pass to ``t``: sleep on hardware, step physics in simulation."""

    def step(self, dt: float) -> None:  # noqa: B027 - hardware's time passes by itself
        """Advance a simulator's time by ``dt`` s when the caller paces the loop. Default (hardware): nothing."""

    # -- what went wrong --
    def report_fault(self, fault: Fault) -> None:
        self._faults.append(fault)

    def faults(self) -> list[Fault]:
        """Faults noticed since the last call."""
        pending, self._faults = self._faults, []
        return pending

    @property
    def lost(self) -> bool:
        """The connection is gone (a fatal fault said so); ``recover`` may bring it back. Default: never."""
        return False

    def recover(self) -> bool:
        """Try to reconnect after the connection was lost; True when every servo answers again.
        Default: nothing to recover (False)."""
        return False

    def check_goals(self, positions: np.ndarray) -> np.ndarray:
        """``positions`` as a float vector of one goal a joint. Raises BackendError otherwise."""
        goals = np.asarray(positions, dtype=float)
        if goals.shape != (len(self.joint_names),):
            raise BackendError(f"{self.name} backend: {goals.size} goals for {len(self.joint_names)} joints")
        return goals

    # -- health, balance, rendering --
    def health(self) -> list[ServoStatus]:
        """Each joint's servo state for /diagnostics. Default: nothing measured."""
        return [ServoStatus(joint=n) for n in self.joint_names]

    def balance(self) -> BalanceReport | None:
        """The fall and foot-slide watch of the run so far, where the backend has one. Default: None."""
        return None

    def scene(self) -> object | None:
        """What a renderer draws (MuJoCo's model and data), where there is a scene. Default: None."""
        return None


"""One driver interface, in the spirit of dynamixel_hardware: real (Dynamixel), simulated (MuJoCo)."""

from __future__ import annotations

import abc
from dataclasses import dataclass, field

import numpy as np


class BackendError(RuntimeError):
    """A backend that cannot connect or talk to its servos; the message says which and why."""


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


class Backend(abc.ABC):
    """What the executor needs of a robot: goals in, states out, time, and faults."""

    joint_names: tuple[str, ...]
    simulated: bool = False  # True: time passes only when wait_until steps it (MuJoCo)

    @abc.abstractmethod
    def connect(self) -> None: ...

    @abc.abstractmethod
    def configure(self) -> None: ...

    @abc.abstractmethod
    def set_torque(self, enabled: bool) -> None: ...

    @abc.abstractmethod
    def write_goals(self, positions: np.ndarray) -> None: ...

    @abc.abstractmethod
    def read_states(self) -> JointStates: ...

    @abc.abstractmethod
    def now(self) -> float:
        """Seconds on the backend's clock (simulated time for MuJoCo)."""

    @abc.abstractmethod
    def wait_until(self, t: float) -> None:
        """Let time pass to ``t``: sleep on hardware, step physics in simulation."""

    def report_fault(self, fault: Fault) -> None:
        self.__dict__.setdefault("_pending_faults", []).append(fault)

    def faults(self) -> list[Fault]:
        """Faults noticed since the last call."""
        return self.__dict__.pop("_pending_faults", [])

    def status(self) -> list[ServoStatus]:
        return [ServoStatus(joint=n) for n in self.joint_names]

    def close(self) -> None:  # noqa: B027 - optional for backends without resources
        pass

"""The control loop of a driver, served: ROS-free, run in a process of its own by the driver nodes
(control_process.py) and in a thread of the caller's by tests.

It owns the backend, the executor and the control loop, ticks every control period in a thread
of its own paced by the monotonic clock (as ros2_control's controller manager runs its update
loop), and sends what each tick read, and every fault and error, to ``sink`` as TickReport and
Event records. Its requests (submit, stop, set_torque, ...) are safe from any thread. Time is the
system clock (``time.time``), the one the header stamps of trajectories are on.

Why a process of its own: Fast DDS's publish at times blocks for about 0.3 s while holding
Python's interpreter lock (ros2/rmw#209), and every thread of the node's process waits with it; a
control loop in that process would leave the servos on one goal for as long.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Protocol

import numpy as np

from dance_description import RobotDescription
from servo_driver.backend import Backend, JointStates, ServoStatus
from servo_driver.controller import ControlLoop, LoopStatus, rest_and_torque_off, run_every, to_rest
from servo_driver.errors import BackendError, TrajectoryRejected
from servo_driver.executor import TrajectoryExecutor
from servo_driver.goals import Goal
from servo_driver.trajectory import Trajectory

LATE_PERIODS = 5  # a simulator's tick that makes up this many periods is reported (fewer: a timer's jitter)
REPORT_EVERY = 1.0  # s: the least time between two reports of one recurring kind (late ticks, tick errors)
ORPHANED_HOLD = 1.0  # s the pose is held, after braking, once the node that commanded the loop is gone


@dataclass(frozen=True)
class TickReport:
    """What one control tick read and commanded."""

    stamp: float  # s, system clock
    position: np.ndarray  # rad
    velocity: np.ndarray  # rad/s
    effort: np.ndarray  # N m
    backend_time: float  # s on the backend's clock (a simulator's time)
    status: LoopStatus


@dataclass(frozen=True)
class Event:
    """Something for the node's log: a fault, a late tick, an error in a tick, the bus back."""

    level: str  # "info", "warning", "error"
    message: str


@dataclass(frozen=True)
class DiagnosticsSnapshot:
    health: list[ServoStatus]
    status: LoopStatus
    recent_messages: list[str]  # the latest faults and errors, oldest first
    safety_interventions: int
    control_stalls: int


Sink = Callable[[TickReport | Event], None]


class Control(Protocol):
    """What a driver node asks of its control loop: a ControlServer, or a ControlProcess serving one."""

    @property
    def alive(self) -> bool: ...

    def submit(self, trajectory: Trajectory) -> Goal: ...

    def stop(self) -> None: ...

    def set_torque(self, enabled: bool) -> str: ...

    def try_recover(self) -> bool: ...

    def status(self) -> LoopStatus: ...

    def diagnostics(self) -> DiagnosticsSnapshot: ...


@dataclass
class _Throttle:
    last: dict[str, float] = field(default_factory=dict)

    def due(self, kind: str, now: float) -> bool:
        if now - self.last.get(kind, -np.inf) < REPORT_EVERY:
            return False
        self.last[kind] = now
        return True


class ControlServer:
    """A connected (and configured) backend's control loop; ``activate`` starts it."""

    def __init__(self, backend: Backend, robot: RobotDescription, rate: float, sink: Sink, paced: bool = True) -> None:
        """``paced``: ``activate`` starts the loop's thread (False: the caller calls ``tick``)."""
        self.backend, self.robot, self.rate, self.sink, self.paced = backend, robot, rate, sink, paced
        self.lock = threading.Lock()
        self.loop: ControlLoop | None = None
        self.halt = threading.Event()
        self.thread: threading.Thread | None = None
        self.throttle = _Throttle()

    @staticmethod
    def now() -> float:
        return time.time()

    @property
    def alive(self) -> bool:
        return self.loop is not None

    # -- life cycle --
    def activate(self, rest: bool = False) -> None:
        """Torque on where the robot stands and start the loop, holding that pose (``rest``: then a
        slow move to the rest pose). Raises BackendError."""
        with self.lock:
            self.backend.set_torque(True)
            executor = TrajectoryExecutor(self.robot.joints, self.rate, initial=self.backend.read_states().position)
            self.loop = ControlLoop(self.backend, executor)
            if rest:
                executor.submit(to_rest(self.robot, executor.command), self.now())
        if self.paced:
            self.halt.clear()
            self.thread = threading.Thread(target=self._run, name="control", daemon=True)
            self.thread.start()

    def deactivate(self, rest: bool = True) -> list[str]:
        """Stop the loop; ``rest``: first a slow move to the rest pose and torque off there (torque
        stays on when a fault stops the move; after a fault that stopped commanding, torque goes
        off where the robot is). Returns the faults' messages."""
        self._stop_thread()
        with self.lock:
            loop, self.loop = self.loop, None
            if loop is None or not rest:
                return []
            if loop.stopped:
                try:
                    self.backend.set_torque(False)
                except BackendError as error:
                    return [f"torque off failed: {error}"]
                return []
            return [fault.message for fault in rest_and_torque_off(loop, self.robot, self.now, time.sleep)]

    def close(self) -> None:
        """Stop the loop where it is (torque stays as it is) and let go of the backend."""
        self.deactivate(rest=False)
        self.backend.close()

    def orphaned(self, hold: float = ORPHANED_HOLD) -> None:
        """The node that commanded the loop is gone: brake, hold the pose ``hold`` s, let go."""
        self.stop()
        self.halt.wait(hold)
        self.close()

    # -- requests --
    def submit(self, trajectory: Trajectory) -> Goal:
        """Run ``trajectory`` (see TrajectoryExecutor.submit). Raises TrajectoryRejected."""
        with self.lock:
            loop = self._active()
            if loop.stopped:
                raise TrajectoryRejected("commanding is stopped after a fault")
            return Goal.submitted(loop, trajectory, self.now())

    def stop(self) -> None:
        """Brake at the acceleration limit and hold."""
        with self.lock:
            if self.loop is not None:
                self.loop.executor.stop()

    def set_torque(self, enabled: bool) -> str:
        """On: hold the measured pose with torque on; off: move slowly to the rest pose first, torque
        going off there. Returns what happens; raises BackendError."""
        with self.lock:
            loop = self._active()
            if enabled:
                loop.executor.reset(self.backend.read_states().position)
                self.backend.set_torque(True)
                return "torque on"
            loop.torque_off_at_rest(self.robot, self.now())
            return "moving to the rest pose; torque goes off there"

    def try_recover(self) -> bool:
        """After a lost bus: reconnect if the backend can, then hold the measured pose."""
        with self.lock:
            recovered = self.loop is not None and self.loop.try_recover()
        if recovered:
            self.sink(Event("warning", "the bus is back: holding the current pose"))
        return recovered

    def status(self) -> LoopStatus:
        with self.lock:
            return self._active().status()

    def diagnostics(self) -> DiagnosticsSnapshot:
        with self.lock:
            loop = self._active()
            executor = loop.executor
            return DiagnosticsSnapshot(self.backend.health(), loop.status(), loop.messages[-3:],
                                       executor.safety.stats.interventions, executor.state.watchdog_trips)

    def _active(self) -> ControlLoop:
        if self.loop is None:
            raise BackendError("the control loop is not running (the driver is not active)")
        return self.loop

    # -- the loop --
    def _run(self) -> None:
        run_every(1.0 / self.rate, self.tick, self.halt, self._tick_failed)

    def _tick_failed(self, error: Exception) -> None:
        if self.throttle.due("error", time.monotonic()):
            self.sink(Event("error", f"control tick failed: {type(error).__name__}: {error}"))

    def _stop_thread(self) -> None:
        self.halt.set()
        if self.thread is not None and self.thread is not threading.current_thread():
            self.thread.join(timeout=5.0)
        self.thread = None

    def tick(self) -> None:
        """One tick: on a simulator, the control periods that passed since the last (one period of
        physics each); on hardware, one."""
        report: TickReport | None = None
        faults: list[str] = []
        with self.lock:
            loop = self.loop
            if loop is None:
                return
            instants = loop.periods_due(self.now())
            last: tuple[float, JointStates] | None = None
            worst = 0.0  # a goal's tracking error is the largest of every period, made up or not
            for instant in instants:
                state, new_faults = loop.tick(float(instant))
                faults += [fault.message for fault in new_faults]
                if state is None:
                    break
                last, worst = (float(instant), state), max(worst, loop.executor.tracking.last_max)
                self.backend.step(loop.executor.dt)  # a simulator's physics; nothing on hardware
            if last is not None:
                stamp, state = last
                report = TickReport(stamp, state.position, state.velocity, state.effort, self.backend.now(),
                                    replace(loop.status(), tracking_error_max=worst))
        if len(instants) >= LATE_PERIODS and self.throttle.due("late", time.monotonic()):
            self.sink(Event("warning", f"control tick late: {len(instants)} periods of physics made up"))
        for message in faults:
            self.sink(Event("error", message))
        if report is not None:
            self.sink(report)

"""The control loop over any backend, ROS-free: the per-tick rules the nodes and ``execute`` share.

Each tick reads the states, steps the executor, writes the safe goals and collects the backend's
faults. A fatal fault (a fall, the bus lost) stops commanding; a requested torque-off first
moves slowly to the rest pose; after a lost bus comes back, the robot holds the pose it is in.
"""

from __future__ import annotations

import contextlib
import gc
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import numpy as np

from dance_description import RobotDescription
from servo_driver.backend import Backend, Fault, JointStates
from servo_driver.errors import BackendError
from servo_driver.executor import TrajectoryExecutor
from servo_driver.trajectory import Trajectory

REST_SPEED = 0.4  # rad/s of the slow moves to and from the rest pose
MAX_CATCH_UP = 0.5  # s: the most of a stall a simulator makes up; beyond it, its time falls behind the clock


@dataclass
class PeriodPacer:
    """The control instants a simulator runs at each tick of a timer that can come late, one
    control period of physics each: the periods that passed on the clock since the first tick,
    less those already run, so simulated time keeps to the clock the trajectory is timed on.

    A late tick makes up the periods it missed (at most MAX_CATCH_UP s of them; beyond that,
    simulated time falls behind); the early tick after it runs none. Run as one period, a late
    tick would move the goal as far as the speed limit allows over the whole delay, with one
    period of physics to follow it.
    """

    dt: float
    last: float | None = None
    owed: float = 0.0  # s of the clock not simulated yet (less than half a period either way after a tick)

    def instants(self, now: float) -> np.ndarray:
        if self.last is None:
            self.last = now
            return np.array([now])
        self.owed += max(now - self.last, 0.0)
        self.last = now
        most = max(1, round(MAX_CATCH_UP / self.dt))
        periods = round(self.owed / self.dt)
        if periods > most:
            periods, self.owed = most, most * self.dt
        self.owed -= periods * self.dt
        return now - self.dt * np.arange(periods - 1, -1, -1)


def run_every(period: float, tick: Callable[[], None], halt: threading.Event,
              on_error: Callable[[Exception], None]) -> None:
    """Call ``tick`` every ``period`` s of the monotonic clock until ``halt`` is set (a control
    loop's thread). A tick that comes late is followed by the next at once and no burst of others
    (a simulator's pacer makes up the periods missed; hardware reads the time); an error in a tick
    goes to ``on_error`` and the loop goes on."""
    due = time.monotonic()
    while not halt.is_set():
        try:
            tick()
        except Exception as error:  # noqa: BLE001 - the loop goes on; on_error says why
            on_error(error)
        due += period
        now = time.monotonic()
        if due < now:
            due = now
        halt.wait(due - now)


@contextlib.contextmanager
def collection_paused() -> Iterator[None]:
    """Python's cyclic garbage collector off for the block: reading a whole song's trajectory makes
    some hundred thousand objects, and the full collections they set off hold the interpreter
    lock 0.1 s at a time, so long that the control loop's thread misses its ticks. The
    messages hold no cycles: reference counting frees them."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def slow_move(names: tuple[str, ...], start: np.ndarray, goal: np.ndarray) -> Trajectory:
    """A move from ``start`` to ``goal`` at REST_SPEED, at least a second long."""
    seconds = max(1.0, float(np.max(np.abs(goal - start))) / REST_SPEED)
    return Trajectory(names, np.array([0.0, seconds]), np.array([start, goal]))


def to_rest(robot: RobotDescription, start: np.ndarray) -> Trajectory:
    """A slow move from ``start`` to the rest pose."""
    return slow_move(robot.joints.names, start, robot.joints.rest)


@dataclass(frozen=True)
class LoopStatus:
    """What a goal and a node read of the control loop after a tick."""

    generation: int  # the executor's: counts submit, reset and stop
    ended_by: str  # why the last trajectory ended before its time ("stop", "reset", "")
    busy: bool  # a trajectory runs or waits to start
    stopped: bool  # commanding stopped by a fatal fault
    last_message: str  # the latest fault or error, "" if none
    tracking_error_rms: float  # rad, of the last tick
    tracking_error_max: float  # rad, of the last tick


@dataclass
class ControlLoop:
    backend: Backend
    executor: TrajectoryExecutor
    stopped: bool = False  # commanding stopped by a fatal fault
    torque_off_when_idle: bool = False
    messages: list[str] = field(default_factory=list)  # every fault and error, in order
    last_goal: np.ndarray | None = None
    pacer: PeriodPacer = field(init=False)

    def __post_init__(self) -> None:
        self.pacer = PeriodPacer(self.executor.dt)

    def periods_due(self, now: float) -> np.ndarray:
        """The instants a caller whose timer paces the loop ticks at ``now``: ``now`` alone on
        hardware, whose time passes by itself; on a simulator, the pacer's (each to be followed by
        ``backend.step`` of one period)."""
        return self.pacer.instants(now) if self.backend.simulated else np.array([now])

    def status(self) -> LoopStatus:
        state, tracking = self.executor.state, self.executor.tracking
        return LoopStatus(state.generation, state.ended_by, self.executor.busy, self.stopped,
                          self.messages[-1] if self.messages else "", tracking.last_rms, tracking.last_max)

    def tick(self, now: float) -> tuple[JointStates | None, list[Fault]]:
        """One control period at ``now``: the states read (None unless the goal was written: then
        ``last_goal`` is what the servos got) and the new faults."""
        if self.stopped:
            return None, []
        state: JointStates | None = None
        errors = []
        try:
            read = self.backend.read_states()
            goal = self.executor.step(now, read.position)
            self.backend.write_goals(goal)
            state, self.last_goal = read, goal
        except BackendError as error:  # a backend that cannot be read or written is not commanded
            errors.append(Fault("backend", "communication", str(error), fatal=True))
        faults = errors + [f for f in self.backend.faults() if f.message not in {e.message for e in errors}]
        for fault in faults:
            self.messages.append(fault.message)
            if fault.fatal:
                self.executor.stop()
                self.stopped = True
        if self.torque_off_when_idle and not self.executor.busy and not self.stopped:
            self.backend.set_torque(False)
            self.torque_off_when_idle = False
        return state, faults

    def torque_off_at_rest(self, robot: RobotDescription, now: float) -> None:
        """Torque goes off only from the rest pose: move there slowly first."""
        self.executor.submit(to_rest(robot, self.executor.command), now)
        self.torque_off_when_idle = True

    def try_recover(self) -> bool:
        """After a lost bus: reconnect if the backend can; on success hold the measured pose."""
        if not (self.stopped and self.backend.lost) or not self.backend.recover():
            return False
        self.executor.reset(self.backend.read_states().position)
        self.stopped = False
        return True


def rest_and_torque_off(loop: ControlLoop, robot: RobotDescription, now: Callable[[], float],
                        wait: Callable[[float], None]) -> list[Fault]:
    """Move slowly to the rest pose, ticking ``loop`` on the clock ``now``, and switch torque off
    there. A fault that stops commanding ends it early with torque on; the faults are returned."""
    faults: list[Fault] = []
    loop.torque_off_at_rest(robot, now())
    try:
        while loop.torque_off_when_idle and not loop.stopped:
            faults += loop.tick(now())[1]
            wait(loop.executor.dt)
    except BackendError as error:  # the torque-off write itself
        faults.append(Fault("backend", "communication", f"torque off failed: {error}", fatal=True))
    return faults


@dataclass
class ExecutionLog:
    times: list[float] = field(default_factory=list)
    commanded: list[np.ndarray] = field(default_factory=list)
    measured: list[np.ndarray] = field(default_factory=list)
    faults: list[Fault] = field(default_factory=list)

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return np.array(self.times), np.array(self.commanded), np.array(self.measured)


def execute(
    backend: Backend,
    executor: TrajectoryExecutor,
    trajectory: Trajectory,
    settle: float = 0.3,
    on_tick: Callable[[float, np.ndarray, np.ndarray], None] | None = None,
) -> ExecutionLog:
    """Run ``trajectory`` on ``backend`` to its end plus ``settle`` seconds.

    Parameters
    ----------
    backend : Backend
        Connected and configured.
    executor : TrajectoryExecutor
        The safety filter every goal passes.
    trajectory : Trajectory
        A start time of 0 starts at the backend's current time.
    settle : float
        s the last pose is held after the end.
    on_tick : callable, optional
        Called each control period with the time (s), the goal and the measured positions (rad).

    Returns
    -------
    ExecutionLog
        Times, goals, measured positions and the faults. It stops early, holding the pose, on a
        fatal fault (a fall, lost communication).
    """
    now = backend.now()
    active = executor.submit(trajectory, now)
    end = active.end_time + settle
    loop = ControlLoop(backend, executor)
    log = ExecutionLog()
    tick = now
    while tick < end:
        state, faults = loop.tick(tick)
        log.faults.extend(faults)
        if state is not None and loop.last_goal is not None:
            log.times.append(tick)
            log.commanded.append(loop.last_goal)
            log.measured.append(state.position)
            if on_tick is not None:
                on_tick(tick, loop.last_goal, state.position)
        if loop.stopped:
            break
        tick += executor.dt
        backend.wait_until(tick)
    return log

"""The trajectory executor: interpolation, replacement, hold, safety filter, tracking, watchdog.

A trajectory submitted while another runs replaces it from its own start time, as in
joint_trajectory_controller: one that starts now takes over at once; one that starts later
waits while the running one goes on (the tail is replaced, the present is not), so a planner
can hand over the next bar while this one is danced.

When the stream of commands stops (a trajectory ends and no new one comes), the executor holds
the last commanded pose. The watchdog counts control ticks that come later than
``watchdog_timeout`` after the previous one; the node reports them on /diagnostics.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from dance_description import JointTable
from servo_driver.safety import SafetyFilter
from servo_driver.trajectory import Trajectory, validate


@dataclass
class Tracking:
    """Tracking error of measured against commanded positions."""

    samples: int = 0
    sum_squares: float = 0.0
    max_error: float = 0.0
    last_rms: float = 0.0
    last_max: float = 0.0

    def add(self, error: np.ndarray) -> None:
        self.last_rms = math.sqrt(float(error @ error) / error.size) if error.size else 0.0
        self.last_max = float(np.abs(error).max()) if error.size else 0.0
        self.samples += 1
        self.sum_squares += self.last_rms**2
        self.max_error = max(self.max_error, self.last_max)

    @property
    def rms(self) -> float:
        return float(np.sqrt(self.sum_squares / self.samples)) if self.samples else 0.0


@dataclass
class ExecutorState:
    active: Trajectory | None = None
    pending: Trajectory | None = None  # submitted to start later than the running one's present
    hold: np.ndarray | None = None
    last_step: float | None = None
    watchdog_trips: int = 0
    generation: int = 0  # counts submit, reset and stop: a goal knows whether it is still the one running
    ended_by: str = ""  # why the last trajectory ended before its time ("stop", "reset")
    events: deque[str] = field(default_factory=lambda: deque(maxlen=100))  # the latest, for diagnostics


class TrajectoryExecutor:
    """Turns trajectories into safe goals at the control rate. ROS-free; nodes and CLI share it."""

    def __init__(self, joints: JointTable, rate_hz: float = 100.0, initial: np.ndarray | None = None,
                 watchdog_timeout: float = 0.1) -> None:
        if rate_hz <= 0:
            raise ValueError(f"control rate must be positive, got {rate_hz}")
        self.joints = joints
        self.rate_hz = rate_hz
        self.dt = 1.0 / rate_hz
        self.watchdog_timeout = watchdog_timeout
        start = joints.rest.copy() if initial is None else np.asarray(initial, dtype=float)
        self.safety = SafetyFilter(joints, self.dt, start)
        self.state = ExecutorState(hold=self.safety.position.copy())
        self.tracking = Tracking()
        self.desired = self.safety.position.copy()

    @property
    def command(self) -> np.ndarray:
        return self.safety.position.copy()

    def submit(self, trajectory: Trajectory, now: float) -> Trajectory:
        """Validate and make ``trajectory`` the running one, replacing any other from its start time.

        Parameters
        ----------
        trajectory : Trajectory
            Times are on the executor's clock (s); a zero start time means now. Joints it does not
            name hold their current command.
        now : float
            The current time, s.

        Returns
        -------
        Trajectory
            The validated trajectory, in the joint table's order.

        Raises
        ------
        TrajectoryRejected
            See ``validate``; the robot keeps its pose.
        """
        checked = validate(trajectory, self.joints)
        start = checked.start_time if checked.start_time > 0 else now
        full = np.tile(self.command, (checked.times.size, 1))
        index = [self.joints.index(n) for n in checked.joint_names]
        full[:, index] = checked.positions
        velocities = None
        if checked.velocities is not None:
            velocities = np.zeros_like(full)
            velocities[:, index] = checked.velocities
        incoming = Trajectory(self.joints.names, checked.times, full, velocities, start)
        self.state.generation += 1
        self.state.ended_by = ""
        if self.state.active is not None and start > now:
            self.state.pending = incoming  # the running one goes on until ``start``
        else:
            self.state.active, self.state.pending = incoming, None
        if incoming.end_time < now:
            self.state.events.append("trajectory ends before now: holding its last point")
        return incoming

    def reset(self, position: np.ndarray) -> None:
        """Forget any trajectory and hold ``position`` (e.g. the measured pose after a reconnection)."""
        self.safety.reset(position)
        self.state.active = self.state.pending = None
        self.state.generation += 1
        self.state.ended_by = "reset"
        self.state.hold = self.safety.position.copy()

    def stop(self) -> None:
        """Drop the trajectory, brake at the acceleration limit and hold where each joint stops."""
        self.state.active = self.state.pending = None
        self.state.generation += 1
        self.state.ended_by = "stop"
        velocity = self.safety.velocity
        braking = velocity * (np.abs(velocity) / (2.0 * self.joints.acceleration_limit) + self.dt / 2)
        self.state.hold = np.clip(self.command + braking, self.joints.lower, self.joints.upper)

    def step(self, now: float, measured: np.ndarray | None = None) -> np.ndarray:
        """The safe goal for time ``now``; call once per control period.

        Parameters
        ----------
        now : float
            The current time, s.
        measured : np.ndarray, optional
            (joints,) measured positions (rad), for the tracking statistics.

        Returns
        -------
        np.ndarray
            (joints,) goal positions (rad) within the joint limits, the speed and acceleration limits
            from the previous goal; the last goal held when the stream has stalled.
        """
        last = self.state.last_step
        if last is not None and now - last > self.watchdog_timeout:
            # a late tick is not a reason to abandon the dance: the safety filter bounds the
            # catch-up; the stall is counted and reported
            self.state.watchdog_trips += 1
            self.state.events.append(f"control loop stalled {now - last:.3f} s")
        self.state.last_step = now
        pending = self.state.pending
        if pending is not None and now >= pending.start_time:
            self.state.active, self.state.pending = pending, None
        active = self.state.active
        if active is not None:
            desired, _ = active.sample(now)
            if now >= active.end_time:
                self.state.hold = active.positions[-1].copy()
                self.state.active = None
        else:
            desired = self.state.hold if self.state.hold is not None else self.command
        self.desired = desired
        elapsed = now - last if last is not None and now > last else self.dt
        goal = self.safety(desired, elapsed)
        if measured is not None:
            self.tracking.add(np.asarray(measured) - goal)
        return goal

    def progress(self, now: float) -> float:
        active = self.state.active
        if active is None:
            return 1.0
        return float(np.clip((now - active.start_time) / max(active.duration, 1e-9), 0.0, 1.0))

    @property
    def busy(self) -> bool:
        return self.state.active is not None or self.state.pending is not None

"""What became of a submitted trajectory: the ExecuteTrajectory action's outcome rules, ROS-free.

A goal succeeds when its trajectory ran to its end; it is preempted when a newer trajectory
(from the topic or another goal) replaced it, or when it was canceled; it is aborted when a
fault stopped commanding or the stop service braked it. Its tracking error is the largest
seen over its own execution. A goal reads the loop through its ``LoopStatus``, which may come
from another process a tick late: a status older than the goal's submission says nothing of it.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

from servo_driver.controller import ControlLoop, LoopStatus
from servo_driver.trajectory import Trajectory


class Outcome(IntEnum):  # the values of ExecuteTrajectory.Result
    SUCCEEDED = 0
    REJECTED = 1
    ABORTED = 2
    PREEMPTED = 3


@dataclass
class Goal:
    start_time: float  # s on the executor's clock
    end_time: float
    generation: int  # the executor's generation its submission made
    tracking_error_max: float = 0.0

    @classmethod
    def submitted(cls, loop: ControlLoop, trajectory: Trajectory, now: float) -> Goal:
        """Submit ``trajectory`` (raises TrajectoryRejected) and follow it."""
        active = loop.executor.submit(trajectory, now)
        return cls(active.start_time, active.end_time, loop.executor.state.generation)

    @property
    def duration(self) -> float:
        return self.end_time - self.start_time

    def progress(self, now: float) -> float:
        return min(1.0, max(0.0, (now - self.start_time) / max(self.duration, 1e-9)))

    def observe(self, status: LoopStatus) -> None:
        """Call with each control tick's status while the goal runs."""
        if status.generation == self.generation:
            self.tracking_error_max = max(self.tracking_error_max, status.tracking_error_max)

    def outcome(self, status: LoopStatus, now: float) -> tuple[Outcome, str] | None:
        """The outcome once there is one, with its message; None while the goal runs."""
        if status.generation < self.generation:
            return None  # read before the goal was submitted
        if status.stopped:
            return Outcome.ABORTED, f"commanding stopped: {status.last_message or 'a fault'}"
        if status.generation != self.generation:
            if status.ended_by == "stop":
                return Outcome.ABORTED, "stopped by dance_controller/stop: holding the pose"
            if status.ended_by == "reset":
                return Outcome.ABORTED, "the driver reset its command (torque on or a reconnection)"
            return Outcome.PREEMPTED, "replaced by a newer trajectory"
        if not status.busy and now >= self.end_time:
            return Outcome.SUCCEEDED, f"done; tracking error at most {self.tracking_error_max:.3f} rad"
        return None

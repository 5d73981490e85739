"""What became of a submitted trajectory: the ExecuteTrajectory action's outcome rules, ROS-free.

A goal succeeds when its trajectory ran to its end; it is preempted when a newer trajectory
(from the topic or another goal) replaced it, or when it was canceled; it is aborted when a
fault stopped commanding or the stop service braked it. Its tracking error is the largest
seen over its own execution.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

from servo_driver.controller import ControlLoop
from servo_driver.trajectory import Trajectory


class Outcome(IntEnum):  # the values of ExecuteTrajectory.Result
    SUCCEEDED = 0
    REJECTED = 1
    ABORTED = 2
    PREEMPTED = 3


@dataclass
class Goal:
    trajectory: Trajectory  # as the executor runs it (absolute start time)
    generation: int
    tracking_error_max: float = 0.0

    @classmethod
    def submitted(cls, loop: ControlLoop, trajectory: Trajectory, now: float) -> Goal:
        """Submit ``trajectory`` (raises TrajectoryRejected) and follow it."""
        active = loop.executor.submit(trajectory, now)
        return cls(active, loop.executor.state.generation)

    def progress(self, now: float) -> float:
        t = self.trajectory
        return min(1.0, max(0.0, (now - t.start_time) / max(t.duration, 1e-9)))

    def observe(self, loop: ControlLoop) -> None:
        """Call each control tick while the goal runs."""
        if loop.executor.state.generation == self.generation:
            self.tracking_error_max = max(self.tracking_error_max, loop.executor.tracking.last_max)

    def outcome(self, loop: ControlLoop, now: float) -> tuple[Outcome, str] | None:
        """The outcome once there is one, with its message; None while the goal runs."""
        executor = loop.executor
        if loop.stopped:
            reason = loop.messages[-1] if loop.messages else "a fault"
            return Outcome.ABORTED, f"commanding stopped: {reason}"
        if executor.state.generation != self.generation:
            if executor.state.ended_by == "stop":
                return Outcome.ABORTED, "stopped by dance_controller/stop: holding the pose"
            if executor.state.ended_by == "reset":
                return Outcome.ABORTED, "the driver reset its command (torque on or a reconnection)"
            return Outcome.PREEMPTED, "replaced by a newer trajectory"
        if not executor.busy and now >= self.trajectory.end_time:
            return Outcome.SUCCEEDED, f"done; tracking error at most {self.tracking_error_max:.3f} rad"
        return None

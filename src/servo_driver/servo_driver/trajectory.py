"""Joint trajectories independent of ROS, and their interpolation (as in joint_trajectory_controller).

A Trajectory is what trajectory_msgs/JointTrajectory carries: joint names, point times from the
start, positions and optionally velocities, and a start time (the header stamp) on the
executor's clock. Between points: cubic Hermite when velocities are given, else linear.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dance_description import JointTable
from servo_driver.errors import TrajectoryRejected


@dataclass
class Trajectory:
    joint_names: tuple[str, ...]
    times: np.ndarray  # (n,) s from start, increasing
    positions: np.ndarray  # (n, J) rad
    velocities: np.ndarray | None = None  # (n, J) rad/s
    start_time: float = 0.0  # s on the executor's clock; the header stamp

    @property
    def duration(self) -> float:
        return float(self.times[-1]) if self.times.size else 0.0

    @property
    def end_time(self) -> float:
        return self.start_time + self.duration

    def sample(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Positions and velocities at absolute time ``t`` (held before the start and after the end)."""
        local = t - self.start_time
        times, q = self.times, self.positions
        if local <= times[0]:
            return q[0].copy(), np.zeros(q.shape[1])
        if local >= times[-1]:
            return q[-1].copy(), np.zeros(q.shape[1])
        i = int(np.searchsorted(times, local, side="right") - 1)
        h = times[i + 1] - times[i]
        s = (local - times[i]) / h
        if self.velocities is None:
            return q[i] + s * (q[i + 1] - q[i]), (q[i + 1] - q[i]) / h
        v = self.velocities
        h00, h10, h01, h11 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2
        pos = h00 * q[i] + h10 * h * v[i] + h01 * q[i + 1] + h11 * h * v[i + 1]
        d00, d10, d01, d11 = 6 * s**2 - 6 * s, 3 * s**2 - 4 * s + 1, -6 * s**2 + 6 * s, 3 * s**2 - 2 * s
        vel = (d00 * q[i] + d10 * h * v[i] + d01 * q[i + 1] + d11 * h * v[i + 1]) / h
        return pos, vel


def validate(trajectory: Trajectory, joints: JointTable, tolerance: float = 1e-6) -> Trajectory:
    """The trajectory reordered to the joint table's order, or the reason it is refused.

    Parameters
    ----------
    trajectory : Trajectory
        Joint names, times (s) and positions (rad), velocities (rad/s) optional.
    joints : JointTable
        The robot's joints and limits.
    tolerance : float
        rad a position may lie outside a limit (rounding).

    Returns
    -------
    Trajectory
        In the joint table's order. Joints the trajectory does not name hold their first
        commanded value from the caller (filled in by the executor).

    Raises
    ------
    TrajectoryRejected
        Unknown joints, NaN, times that do not increase, or positions outside the joint limits.
    """
    names = tuple(trajectory.joint_names)
    unknown = [n for n in names if n not in joints.names]
    if unknown:
        raise TrajectoryRejected(f"unknown joints {', '.join(unknown)}; the robot's joints are {', '.join(joints.names)}")
    if len(set(names)) != len(names):
        raise TrajectoryRejected("joint names repeat")
    times = np.asarray(trajectory.times, dtype=float)
    positions = np.asarray(trajectory.positions, dtype=float)
    if times.ndim != 1 or times.size == 0:
        raise TrajectoryRejected("a trajectory needs at least one point")
    if positions.shape != (times.size, len(names)):
        raise TrajectoryRejected(f"positions have shape {positions.shape}, expected {(times.size, len(names))}")
    if not np.all(np.isfinite(times)) or not np.all(np.isfinite(positions)):
        raise TrajectoryRejected("times or positions are not finite (NaN or inf)")
    if times[0] < 0 or np.any(np.diff(times) <= 0):
        raise TrajectoryRejected("time_from_start must be non-negative and strictly increasing")
    velocities = None
    if trajectory.velocities is not None and np.size(trajectory.velocities):
        velocities = np.asarray(trajectory.velocities, dtype=float)
        if velocities.shape != positions.shape or not np.all(np.isfinite(velocities)):
            raise TrajectoryRejected("velocities must be finite and shaped like positions")
    index = [joints.index(n) for n in names]
    lower, upper = joints.lower[index], joints.upper[index]
    outside = np.any((positions < lower - tolerance) | (positions > upper + tolerance), axis=0)
    if outside.any():
        bad = [f"{names[j]} ({positions[:, j].min():.3f}..{positions[:, j].max():.3f} not in [{lower[j]}, {upper[j]}])" for j in np.flatnonzero(outside)]
        raise TrajectoryRejected(f"points outside joint limits: {', '.join(bad)}")
    return Trajectory(names, times, positions, velocities, float(trajectory.start_time))

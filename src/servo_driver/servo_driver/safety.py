"""The safety filter every command passes on its way to a servo.

Per control period dt and joint: the goal is clamped to the joint limits; the velocity toward it
is limited so the joint can still stop at the goal under the acceleration limit (the
discrete-time bound |v| <= a dt (sqrt(1/4 + 2 |e| / (a dt^2)) - 1/2), which does not
overshoot); then the change of velocity is limited to a dt, the velocity to the speed limit, and the result clamped to the limits again. So no command leaves the limits or
exceeds the speed limit, whatever the input (NaN included: a NaN goal holds the last command).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dance_description import JointTable

MAX_PERIODS = 3.0  # a late tick may move at most this many nominal periods' worth


def _clip(x: np.ndarray, low: np.ndarray | float, high: np.ndarray | float) -> np.ndarray:
    # np.clip's dispatch costs more than the arithmetic on 20 joints; this runs every tick
    return np.minimum(np.maximum(x, low), high)


def _count(changed: np.ndarray) -> int:
    return int(np.count_nonzero(changed))


@dataclass
class SafetyStats:
    position_clamps: int = 0
    velocity_limits: int = 0
    acceleration_limits: int = 0
    non_finite: int = 0

    @property
    def interventions(self) -> int:
        return self.position_clamps + self.velocity_limits + self.acceleration_limits + self.non_finite


class SafetyFilter:
    def __init__(self, joints: JointTable, dt: float, initial: np.ndarray) -> None:
        if dt <= 0:
            raise ValueError(f"control period must be positive, got {dt}")
        self.joints = joints
        self.dt = dt
        self.position = np.clip(np.asarray(initial, dtype=float), joints.lower, joints.upper)
        self.velocity = np.zeros_like(self.position)
        self.stats = SafetyStats()

    def reset(self, position: np.ndarray) -> None:
        self.position = np.clip(np.asarray(position, dtype=float), self.joints.lower, self.joints.upper)
        self.velocity = np.zeros_like(self.position)

    def __call__(self, goal: np.ndarray, dt: float | None = None) -> np.ndarray:
        """The safe command for ``goal`` after ``dt`` s (default: the nominal period)."""
        j = self.joints
        dt = self.dt if dt is None else min(max(float(dt), 1e-4), MAX_PERIODS * self.dt)
        goal = np.asarray(goal, dtype=float)
        finite = np.isfinite(goal)
        self.stats.non_finite += _count(~finite)
        goal = np.where(finite, goal, self.position)
        clamped = _clip(goal, j.lower, j.upper)
        self.stats.position_clamps += _count(np.abs(clamped - goal) > 1e-9)
        error = clamped - self.position
        wanted = error / dt
        a_dt = j.acceleration_limit * dt
        stoppable = a_dt * (np.sqrt(0.25 + 2.0 * np.abs(error) / (a_dt * dt)) - 0.5)
        wanted = _clip(wanted, -stoppable, stoppable)
        change = _clip(wanted - self.velocity, -j.acceleration_limit * dt, j.acceleration_limit * dt)
        self.stats.acceleration_limits += _count(np.abs(change - (wanted - self.velocity)) > 1e-9)
        velocity = self.velocity + change
        limited = _clip(velocity, -j.velocity_limit, j.velocity_limit)
        self.stats.velocity_limits += _count(np.abs(limited - velocity) > 1e-9)
        position = _clip(self.position + limited * dt, j.lower, j.upper)
        self.velocity = (position - self.position) / dt
        self.position = position
        return position.copy()

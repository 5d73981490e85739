"""Property: whatever the goals (wild ones included), no command leaves the limits or the speed limit."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from dance_description import load_robot
from servo_driver.executor import TrajectoryExecutor
from servo_driver.safety import SafetyFilter
from servo_driver.trajectory import Trajectory

JOINTS = load_robot().joints
DT = 0.01
wild = st.one_of(st.floats(min_value=-1e6, max_value=1e6), st.sampled_from([np.nan, np.inf, -np.inf]))


@settings(max_examples=200, deadline=None)
@given(arrays(np.float64, (30, len(JOINTS.names)), elements=wild))
def test_filtered_commands_stay_inside_limits_and_speed(goals: np.ndarray) -> None:
    safety = SafetyFilter(JOINTS, DT, JOINTS.rest)
    previous = safety.position.copy()
    for goal in goals:
        command = safety(goal)
        assert np.all(np.isfinite(command))
        assert np.all(JOINTS.within_limits(command))
        assert np.all(np.abs(command - previous) <= JOINTS.velocity_limit * DT + 1e-12)
        previous = command


@settings(max_examples=60, deadline=None)
@given(arrays(np.float64, (12, len(JOINTS.names)), elements=st.floats(-3.0, 3.0)),
       st.lists(st.floats(0.001, 0.5), min_size=12, max_size=12))
def test_random_trajectories_through_the_executor(points: np.ndarray, steps: list[float]) -> None:
    points = np.clip(points, JOINTS.lower, JOINTS.upper)
    executor = TrajectoryExecutor(JOINTS, 1 / DT)
    executor.submit(Trajectory(JOINTS.names, np.cumsum(steps), points), now=0.0)
    previous = executor.command
    for tick in range(int(sum(steps) / DT) + 20):
        command = executor.step(tick * DT)
        assert np.all(JOINTS.within_limits(command))
        assert np.all(np.abs(command - previous) <= JOINTS.velocity_limit * DT + 1e-12)
        previous = command


def test_filter_is_transparent_to_a_feasible_motion() -> None:
    safety = SafetyFilter(JOINTS, DT, JOINTS.rest)
    t = np.arange(0, 2, DT)
    goal = JOINTS.rest[None, :] + 0.2 * (1 - np.cos(np.pi * t))[:, None]
    out = np.array([safety(g) for g in goal])
    assert np.max(np.abs(out - goal)) < 2 * np.pi / 4096, "within one encoder tick of the goal"

"""Real MuJoCo physics behind the same interface the hardware has."""

from __future__ import annotations

import numpy as np
import pytest

from dance_description import load_robot
from servo_driver.controller import execute
from servo_driver.errors import BackendError
from servo_driver.executor import TrajectoryExecutor
from servo_driver.mujoco_backend import MujocoBackend
from servo_driver.trajectory import Trajectory

ROBOT = load_robot()
JOINTS = ROBOT.joints
TRACKING_RMSE = 0.05  # rad: the stated tracking error of a smooth arm wave


def test_stands_still_at_rest() -> None:
    sim = MujocoBackend(robot=ROBOT)
    sim.connect()
    sim.wait_until(2.0)
    assert not sim.balance().fell and sim.balance().max_foot_slide < 0.005
    assert np.allclose(sim.read_states().position, JOINTS.rest, atol=0.05)


def test_a_smooth_trajectory_is_tracked() -> None:
    sim = MujocoBackend(robot=ROBOT)
    sim.connect()
    t = np.arange(0, 4, 0.01)
    q = np.tile(JOINTS.rest, (t.size, 1))
    for name in ("l_shoulder_roll", "r_shoulder_pitch", "l_elbow"):
        j = JOINTS.index(name)
        q[:, j] = np.clip(JOINTS.rest[j] + 0.6 * np.sin(np.pi * t) ** 2, JOINTS.lower[j], JOINTS.upper[j])
    log = execute(sim, TrajectoryExecutor(JOINTS, 100.0), Trajectory(JOINTS.names, t, q))
    _, commanded, measured = log.arrays()
    rmse = float(np.sqrt(np.mean((measured - commanded) ** 2)))
    assert rmse < TRACKING_RMSE
    assert not sim.balance().fell


def test_a_toppling_trajectory_is_reported_as_a_fall() -> None:
    sim = MujocoBackend(robot=ROBOT)
    sim.connect()
    lean = JOINTS.rest.copy()
    for name, value in {"l_hip_roll": 0.7, "r_hip_roll": 0.4, "l_ankle_roll": -0.5, "r_ankle_roll": -0.5,
                        "l_hip_pitch": -0.9, "r_hip_pitch": -0.9, "l_knee": 0.0, "r_knee": 0.0}.items():
        lean[JOINTS.index(name)] = value
    trajectory = Trajectory(JOINTS.names, np.array([0.0, 1.0, 3.0]), np.array([JOINTS.rest, lean, lean]))
    log = execute(sim, TrajectoryExecutor(JOINTS, 100.0), trajectory)
    assert sim.balance().fell
    assert any(f.kind == "fall" and f.fatal for f in log.faults)


def test_the_viewer_without_a_display_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    with pytest.raises(BackendError, match="the MuJoCo viewer needs a display"):
        MujocoBackend(viewer=True).connect()

"""Is a clip physically feasible? Play it in MuJoCo at its native tempo and watch.

A clip passes when the robot stays on its feet, no sole slides more than the backend's
tolerance, no commanded position leaves the joint limits, and the peak commanded joint speed
stays under ``SPEED_RATIO_LIMIT`` of the servo's no-load speed.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from dance_description import RobotDescription
from motion_library.library import ClipEntry
from servo_driver.controller import execute
from servo_driver.executor import TrajectoryExecutor
from servo_driver.mujoco_backend import SLIDE_TOLERANCE, MujocoBackend
from servo_driver.trajectory import Trajectory

SPEED_RATIO_LIMIT = 0.7
CONTROL_RATE = 100.0


@dataclass
class ClipCheck:
    clip: str
    passed: bool
    fell: bool
    min_torso_height: float
    max_foot_slide: float
    max_tilt_deg: float
    limit_violations: int
    peak_speed_ratio: float
    tracking_rmse_rad: float
    problems: list[str]

    def to_dict(self) -> dict:
        return asdict(self)


def clip_trajectory(entry: ClipEntry, tempo_bpm: float | None = None, rate_hz: float = CONTROL_RATE) -> Trajectory:
    times, positions, velocities = entry.clip.sample(tempo_bpm, rate_hz)
    return Trajectory(entry.clip.joint_names, times, positions, velocities)


def check_clip(entry: ClipEntry, robot: RobotDescription, backend: MujocoBackend | None = None,
               tempo_bpm: float | None = None) -> ClipCheck:
    """Play a clip in MuJoCo and judge whether the robot can dance it.

    Parameters
    ----------
    entry : ClipEntry
        The clip (or its mirror) and its features.
    robot : RobotDescription
        The robot whose MJCF and limits are used.
    backend : MujocoBackend, optional
        A simulator to reuse (it is reset to the clip's first pose).
    tempo_bpm : float, optional
        Tempo to play at (default: the clip's own).

    Returns
    -------
    ClipCheck
        Passed, and why not: a fall, foot slide above the tolerance, commands outside the joint
        limits, peak commanded speed >= SPEED_RATIO_LIMIT of the servos' no-load speed; with the
        tilt (deg), slide (m) and tracking error (rad) measured.
    """
    sim = backend or MujocoBackend(robot=robot)
    if sim.model is None:
        sim.connect()
    trajectory = clip_trajectory(entry, tempo_bpm)
    sim.reset(trajectory.positions[0])
    executor = TrajectoryExecutor(robot.joints, CONTROL_RATE, initial=trajectory.positions[0])
    log = execute(sim, executor, trajectory, settle=0.5)
    _, commanded, measured = log.arrays()
    joints = robot.joints
    violations = int(np.sum(~joints.within_limits(commanded)))
    speed = np.abs(np.diff(commanded, axis=0)) * CONTROL_RATE
    ratio = float(speed.max() / robot.no_load_speed) if speed.size else 0.0
    report = sim.balance()
    problems = []
    if report.fell:
        problems.append(f"fell at t={report.fall_time:.2f} s")
    if report.max_foot_slide > SLIDE_TOLERANCE:
        problems.append(f"a foot slid {report.max_foot_slide * 100:.1f} cm")
    if violations:
        problems.append(f"{violations} commands outside joint limits")
    if ratio >= SPEED_RATIO_LIMIT:
        problems.append(f"peak speed {ratio:.0%} of no-load speed (limit {SPEED_RATIO_LIMIT:.0%})")
    return ClipCheck(
        clip=entry.key,
        passed=not problems,
        fell=report.fell,
        min_torso_height=float(report.min_torso_height),
        max_foot_slide=float(report.max_foot_slide),
        max_tilt_deg=float(np.degrees(report.max_tilt)),
        limit_violations=violations,
        peak_speed_ratio=ratio,
        tracking_rmse_rad=float(np.sqrt(np.mean((measured - commanded) ** 2))),
        problems=problems,
    )

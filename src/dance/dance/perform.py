"""``dance perform``: analysis, plan and execution without ROS, in MuJoCo or on Dynamixel servos.

Timing: the trajectory starts ``preroll`` before the music; the first audio sample sounds at
trajectory start + preroll - ``latency_offset`` ("s the audio output lags behind the servos",
the music_player's parameter: `dance calibrate` sets it to minus the measured servo lag, so the
audio waits for the servos). Music time, by which the report measures the beats, counts from
that sample. The robot first moves slowly from where it stands to the dance's first pose (when it
is not there already); with ``torque_off_at_rest`` (the servos: a robot left under torque
unattended is not safe) it moves back to rest after the dance and torque goes off there.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from dance.report import against_reference, beat_alignment, sync_offsets
from dance.video import VideoWriter
from dance_planner.planner import Plan, plan_trajectory
from motion_library.features import motion_beat_times
from motion_library.library import MotionLibrary
from music_analyzer.analysis import MusicAnalysis
from servo_driver.backend import Backend
from servo_driver.controller import ControlLoop, execute, rest_and_torque_off, slow_move
from servo_driver.executor import TrajectoryExecutor
from servo_driver.mujoco_backend import MujocoBackend

AT_POSE = 0.01  # rad: nearer than this to the first pose, there is no slow move to it

SETTLE = 0.5  # s recorded after the dance


@dataclass
class Performance:
    report: dict[str, Any]
    times: np.ndarray  # s, music time
    commanded: np.ndarray
    measured: np.ndarray
    stopped: bool = False  # a fatal fault (a fall, the bus lost, a servo fault under the stop policy) ended the dance


def perform(
    analysis: MusicAnalysis,
    plan: Plan,
    library: MotionLibrary,
    backend: Backend,
    video: Path | None = None,
    progress: Callable[[float], None] | None = None,
    latency_offset: float = 0.0,
    duration: float | None = None,
    reference_beats: np.ndarray | None = None,
    torque_off_at_rest: bool = False,
) -> Performance:
    """Dance ``plan`` on a connected, configured ``backend``, in time with the music, and measure it.

    Parameters
    ----------
    analysis : MusicAnalysis
        The song (its beats are the music time base).
    plan : Plan
        The planned dance and its trajectory.
    library : MotionLibrary
        The clips the plan uses.
    backend : Backend
        MuJoCo, the Dynamixel servos or the dummy; the robot first moves slowly to the dance's
        first pose when it is away from it.
    video : Path, optional
        An MP4 to render (backends with a scene).
    progress : callable, optional
        Called with the fraction danced.
    latency_offset : float
        s added to every command time, for the audio output's latency.
    duration : float, optional
        s of the dance to perform (default: all).
    reference_beats : np.ndarray, optional
        The song's true beat times (s): the report then scores the motion against them.
    torque_off_at_rest : bool
        Return to rest and turn the torque off at the end (hardware).

    Returns
    -------
    Performance
        The execution log and the report (beat alignment, tracking, balance, faults, and
        ``reference`` when ``reference_beats`` is given).
    """
    robot = library.robot
    executor = TrajectoryExecutor(robot.joints, plan.rate_hz, initial=backend.read_states().position)
    backend.set_torque(True)
    first = plan.synthesis.positions[0]
    if np.max(np.abs(first - executor.command)) > AT_POSE:
        execute(backend, executor, slow_move(robot.joints.names, executor.command, first), settle=0.2)
    trajectory = plan_trajectory(plan, start_time=backend.now() + 0.05, duration=duration)
    preroll = plan.synthesis.preroll
    audio_start = trajectory.start_time + preroll - latency_offset
    writer = VideoWriter(video, backend, analysis.audio, audio_start - backend.now()) if video is not None else None

    def tick(t: float, goal: np.ndarray, measured: np.ndarray) -> None:
        if writer is not None:
            writer(t)
        if progress is not None:
            progress(min(1.0, (t - trajectory.start_time) / max(trajectory.duration, 1e-9)))

    log = execute(backend, executor, trajectory, settle=SETTLE, on_tick=tick)
    if writer is not None:
        writer.close()
    stopped = any(f.fatal for f in log.faults)
    if torque_off_at_rest and not stopped:
        rest_and_torque_off(ControlLoop(backend, executor), robot, backend.now,
                            lambda dt: backend.wait_until(backend.now() + dt))
    times, commanded, measured = log.arrays()
    music_time = times - audio_start
    report = measure(analysis, plan, library, backend, music_time, commanded, measured, executor, log.faults, duration,
                     reference_beats)
    return Performance(report, music_time, commanded, measured, stopped)


def measure(analysis: MusicAnalysis, plan: Plan, library: MotionLibrary, backend: Backend, music_time: np.ndarray,
            commanded: np.ndarray, measured: np.ndarray, executor: TrajectoryExecutor, faults: list,
            duration: float | None, reference_beats: np.ndarray | None = None) -> dict[str, Any]:
    """The report of one performance (its JSON contract: src/dance/README.md)."""
    kinematics = library.kinematics
    beats = np.array(analysis.beats)
    end = plan.segments[-1].end if duration is None else min(plan.segments[-1].end, duration)
    danced = beats[(beats >= plan.segments[0].start) & (beats < end)]
    measured_beats = motion_beat_times(music_time, measured, kinematics)
    bas, _ = beat_alignment(danced, measured_beats)
    offsets, lags = sync_offsets(danced, motion_beat_times(music_time, commanded, kinematics), measured_beats)
    abs_ms = np.abs(offsets) * 1000.0
    joints = library.robot.joints
    speed = np.abs(np.diff(commanded, axis=0)) / np.maximum(np.diff(music_time)[:, None], 1e-9)
    balance = backend.balance()
    truth = against_reference(np.asarray(reference_beats, dtype=float), plan.segments[0].start, end, measured_beats) \
        if reference_beats is not None else None
    return {
        "song": analysis.audio,
        "duration": analysis.duration,
        "backend": backend.name,
        "fell": bool(balance.fell) if balance else False,
        "fall_detection": "mujoco" if balance else "none",
        "min_torso_height": float(balance.min_torso_height) if balance else None,
        "max_foot_slide": float(balance.max_foot_slide) if balance else None,
        "bas": bas,
        "beat_offset_ms": {"median": float(np.median(abs_ms)) if abs_ms.size else None,
                           "p95": float(np.percentile(abs_ms, 95)) if abs_ms.size else None,
                           "accented_beats": float(offsets.size / max(danced.size, 1))},
        "lag_ms": float(np.median(lags) * 1000.0) if lags.size else None,
        "limit_violations": int(np.sum(~joints.within_limits(commanded))),
        "peak_speed_ratio": float(speed.max() / library.robot.no_load_speed),
        "tracking_rmse_rad": float(np.sqrt(np.mean((measured - commanded) ** 2))),
        "safety_interventions": executor.safety.stats.interventions,
        "faults": [f.message for f in faults],
        "plan": {"score": plan.score, "criteria": plan.criteria, "solver": plan.solver},
        "reference": truth,
    }


def perform_in_sim(analysis: MusicAnalysis, plan: Plan, library: MotionLibrary, video: Path | None = None,
                   progress: Callable[[float], None] | None = None, latency_offset: float = 0.0,
                   duration: float | None = None, reference_beats: np.ndarray | None = None) -> Performance:
    backend = MujocoBackend(robot=library.robot)
    backend.connect()
    return perform(analysis, plan, library, backend, video, progress, latency_offset, duration, reference_beats)


def write_report(report: dict[str, Any], path: Path) -> None:
    path.write_text(json.dumps(report, indent=1) + "\n")

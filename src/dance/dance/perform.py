"""``dance perform``: analysis, plan and execution without ROS, in MuJoCo or on Dynamixel servos."""

from __future__ import annotations

import json
import shutil
import subprocess
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from dance.report import beat_alignment, motion_beats
from dance_planner.planner import Plan
from motion_library.kinematics import Kinematics
from motion_library.library import MotionLibrary
from music_analyzer.analysis import MusicAnalysis
from servo_driver.controller import execute
from servo_driver.executor import TrajectoryExecutor
from servo_driver.mujoco_backend import MujocoBackend
from servo_driver.trajectory import Trajectory

VIDEO_FPS = 30
VIDEO_SIZE = (640, 360)


class PerformError(RuntimeError):
    pass


def plan_trajectory(plan: Plan, start_time: float = 0.0) -> Trajectory:
    """The plan's trajectory; its start (the first point) is ``preroll`` before the music starts."""
    s = plan.synthesis
    return Trajectory(plan.joint_names, s.times - s.times[0], s.positions, s.velocities, start_time)


@dataclass
class Performance:
    report: dict[str, Any]
    times: np.ndarray
    commanded: np.ndarray
    measured: np.ndarray


class _VideoWriter:
    def __init__(self, path: Path, backend: MujocoBackend, audio: str, audio_offset: float) -> None:
        import mujoco

        ffmpeg = shutil.which("ffmpeg")
        if ffmpeg is None:
            raise PerformError("--video needs ffmpeg (Debian package ffmpeg)")
        width, height = VIDEO_SIZE
        self.renderer = mujoco.Renderer(backend.model, height=height, width=width)
        self.backend = backend
        self.next_frame = 0.0
        command = [ffmpeg, "-v", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{width}x{height}",
                   "-r", str(VIDEO_FPS), "-i", "-", "-itsoffset", f"{audio_offset:.3f}", "-i", audio,
                   "-map", "0:v", "-map", "1:a", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-preset", "veryfast",
                   "-c:a", "aac", "-shortest", str(path)]
        self.process = subprocess.Popen(command, stdin=subprocess.PIPE)

    def __call__(self, t: float) -> None:
        import mujoco

        while t >= self.next_frame:
            self.renderer.update_scene(self.backend.data, camera="front")
            for flag in (mujoco.mjtRndFlag.mjRND_SHADOW, mujoco.mjtRndFlag.mjRND_REFLECTION, mujoco.mjtRndFlag.mjRND_SKYBOX):
                self.renderer.scene.flags[flag] = False  # 3.5x faster in software (OSMesa) rendering
            assert self.process.stdin is not None
            self.process.stdin.write(self.renderer.render().tobytes())
            self.next_frame += 1.0 / VIDEO_FPS

    def close(self) -> None:
        assert self.process.stdin is not None
        self.process.stdin.close()
        if self.process.wait() != 0:
            raise PerformError("ffmpeg could not write the video")


def perform_in_sim(
    analysis: MusicAnalysis,
    plan: Plan,
    library: MotionLibrary,
    video: Path | None = None,
    progress: Callable[[float], None] | None = None,
    latency_offset: float = 0.0,
) -> Performance:
    backend = MujocoBackend(robot=library.robot)
    backend.connect()
    preroll = plan.synthesis.preroll
    trajectory = plan_trajectory(plan, start_time=backend.now())
    executor = TrajectoryExecutor(library.robot.joints, plan.rate_hz, initial=library.robot.joints.rest)
    writer = _VideoWriter(video, backend, analysis.audio, preroll + latency_offset) if video else None

    def tick(t: float, goal: np.ndarray, measured: np.ndarray) -> None:
        if writer is not None:
            writer(t)
        if progress is not None:
            progress(min(1.0, (t - trajectory.start_time) / max(trajectory.duration, 1e-9)))

    log = execute(backend, executor, trajectory, settle=0.5, on_tick=tick)
    if writer is not None:
        writer.close()
    times, commanded, measured = log.arrays()
    music_time = times - trajectory.start_time - preroll  # s since the first audio sample
    kinematics = Kinematics(library.robot)
    beats = np.array(analysis.beats)
    danced = beats[(beats >= plan.segments[0].start) & (beats < plan.segments[-1].end)]
    bas, offsets = beat_alignment(danced, motion_beats(music_time, measured, kinematics))
    abs_ms = np.abs(offsets) * 1000.0
    joints = library.robot.joints
    speed = np.abs(np.diff(commanded, axis=0)) * plan.rate_hz
    report = {
        "song": analysis.audio,
        "duration": analysis.duration,
        "backend": "mujoco",
        "fell": backend.report.fell,
        "min_torso_height": float(backend.report.min_torso_height),
        "max_foot_slide": float(backend.report.max_foot_slide),
        "bas": bas,
        "beat_offset_ms": {"median": float(np.median(abs_ms)), "p95": float(np.percentile(abs_ms, 95))},
        "limit_violations": int(np.sum(~joints.within_limits(commanded))),
        "peak_speed_ratio": float(speed.max() / library.robot.no_load_speed),
        "tracking_rmse_rad": float(np.sqrt(np.mean((measured - commanded) ** 2))),
        "safety_interventions": executor.safety.stats.interventions,
        "faults": [f.message for f in log.faults],
        "plan": {"score": plan.score, "criteria": plan.criteria, "solver": plan.solver},
    }
    return Performance(report, times, commanded, measured)


def write_report(report: dict[str, Any], path: Path) -> None:
    path.write_text(json.dumps(report, indent=1) + "\n")

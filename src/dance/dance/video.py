"""Offscreen video of the simulated robot with the song as its audio track (OSMesa + ffmpeg)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path
from typing import Any

import numpy as np

from dance.errors import VideoError
from servo_driver.backend import Backend

VIDEO_FPS = 30
VIDEO_SIZE = (640, 360)


class VideoWriter:
    """Call with the backend's time every control tick; frames are taken at VIDEO_FPS."""

    def __init__(self, path: Path, backend: Backend, audio: str, audio_offset: float) -> None:
        import mujoco

        scene = backend.scene()
        if scene is None:
            raise VideoError("--video renders the simulated robot: the backend has no scene (perform without --port)")
        parts: Any = scene  # MuJoCo's (MjModel, MjData)
        model, self.data = parts[0], parts[1]
        ffmpeg = shutil.which("ffmpeg")
        if ffmpeg is None:
            raise VideoError("--video needs ffmpeg (Debian package ffmpeg)")
        width, height = VIDEO_SIZE
        self.renderer = mujoco.Renderer(model, height=height, width=width)
        self.backend = backend
        self.next_frame = backend.now()
        command = [ffmpeg, "-v", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{width}x{height}",
                   "-r", str(VIDEO_FPS), "-i", "-", "-itsoffset", f"{audio_offset:.3f}", "-i", audio,
                   "-map", "0:v", "-map", "1:a", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-preset", "veryfast",
                   "-c:a", "aac", "-shortest", str(path)]
        self.process = subprocess.Popen(command, stdin=subprocess.PIPE)

    def __call__(self, t: float) -> None:
        while t >= self.next_frame:
            self.frame()
            self.next_frame += 1.0 / VIDEO_FPS

    def frame(self) -> None:
        """One frame of the scene as it is now."""
        import mujoco

        self.renderer.update_scene(self.data, camera="front")
        for flag in (mujoco.mjtRndFlag.mjRND_SHADOW, mujoco.mjtRndFlag.mjRND_REFLECTION, mujoco.mjtRndFlag.mjRND_SKYBOX):
            self.renderer.scene.flags[flag] = False  # 3.5x faster in software (OSMesa) rendering
        assert self.process.stdin is not None
        self.process.stdin.write(self.renderer.render().tobytes())

    def replay(self, states: list[np.ndarray]) -> None:
        """A frame for each of ``states`` (MuJoCo qpos, taken VIDEO_FPS a second), then close."""
        import mujoco

        model = self.renderer.model
        for qpos in states:
            self.data.qpos[:] = qpos
            mujoco.mj_forward(model, self.data)
            self.frame()
        self.close()

    def close(self) -> None:
        assert self.process.stdin is not None
        self.process.stdin.close()
        if self.process.wait() != 0:
            raise VideoError("ffmpeg could not write the video")

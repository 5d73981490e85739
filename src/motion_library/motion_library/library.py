"""The motion library: clips from folders, their features computed once and cached by file."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dance_description import RobotDescription, load_robot
from motion_library.clip import Clip, ClipError, load_clip
from motion_library.features import (
    FRAMES_PER_BEAT,
    PROFILE_FRAMES_PER_BEAT,
    MotionFeatures,
    beat_agreement,
    kinematic_beats,
    motion_features,
    speed_profile,
)
from motion_library.kinematics import Kinematics

DEFAULT_CLIPS = Path(__file__).resolve().parent / "clips"


@dataclass(frozen=True)
class ClipEntry:
    """A playable clip (mirrored variants are entries of their own) with its features."""

    clip: Clip
    features: MotionFeatures
    motion_beats: np.ndarray  # in beats, from the motion itself
    beat_agreement: float  # fraction of motion beats on a declared (whole) beat
    speed_profile: np.ndarray | None = None  # features.speed_profile; None: not computed (a clip from a message)

    @property
    def key(self) -> str:
        return self.clip.key


def _fine_points(clip: Clip, kinematics: Kinematics) -> np.ndarray:
    return kinematics.points(clip.pose_at(np.arange(clip.beats * PROFILE_FRAMES_PER_BEAT + 1) / PROFILE_FRAMES_PER_BEAT))


def speed_profile_of(clip: Clip, kinematics: Kinematics) -> np.ndarray:
    return speed_profile(_fine_points(clip, kinematics))


def analyse(clip: Clip, kinematics: Kinematics) -> ClipEntry:
    """A clip's entry: its motion features and motion beats, from the joint positions it makes."""
    fine = _fine_points(clip, kinematics)
    points = fine[:: PROFILE_FRAMES_PER_BEAT // FRAMES_PER_BEAT]
    motion_beats = kinematic_beats(points, rate_hz=FRAMES_PER_BEAT, smoothing_frames=0.0) / FRAMES_PER_BEAT
    return ClipEntry(
        clip=clip,
        features=motion_features(points),
        motion_beats=motion_beats,
        beat_agreement=beat_agreement(motion_beats, np.arange(clip.beats + 1.0), tolerance=1.0 / FRAMES_PER_BEAT),
        speed_profile=speed_profile(fine),
    )


class MotionLibrary:
    """Clips of one robot from one or more folders; ``entries`` lists every playable variant."""

    def __init__(self, folders: list[str | Path] | None = None, robot: RobotDescription | None = None) -> None:
        self.robot = robot or load_robot()
        self.folders = [Path(f) for f in (folders or [DEFAULT_CLIPS])]
        self.kinematics = Kinematics(self.robot)
        self._cache: dict[Path, tuple[float, int, list[ClipEntry]]] = {}
        self.entries: list[ClipEntry] = []
        self.reload()

    def reload(self) -> bool:
        """Re-read changed clip files; returns True when anything changed."""
        files: list[Path] = []
        for folder in self.folders:
            if not folder.is_dir():
                raise ClipError(f"{folder}: clip library folder does not exist")
            files.extend(sorted(folder.glob("*.yaml")))
        if not files:
            raise ClipError(f"no clips (*.yaml) in {', '.join(str(f) for f in self.folders)}")
        changed = set(self._cache) != set(files)
        for path in files:
            stat = path.stat()
            cached = self._cache.get(path)
            if cached is None or cached[:2] != (stat.st_mtime, stat.st_size):
                self._cache[path] = (stat.st_mtime, stat.st_size, self._entries_of(load_clip(path, self.robot.joints)))
                changed = True
        for path in set(self._cache) - set(files):
            del self._cache[path]
        entries = [e for path in files for e in self._cache[path][2]]
        seen: dict[str, str] = {}
        for entry in entries:
            if entry.key in seen:
                raise ClipError(f"{entry.clip.source}: name {entry.clip.name!r} is used by {seen[entry.key]} too")
            seen[entry.key] = entry.clip.source
        self.entries = entries
        return changed

    def _entries_of(self, clip: Clip) -> list[ClipEntry]:
        variants = [clip, clip.mirror(self.robot.joints)] if clip.mirrorable else [clip]
        return [self._analyse(c) for c in variants]

    def _analyse(self, clip: Clip) -> ClipEntry:
        return analyse(clip, self.kinematics)

    def get(self, key: str) -> ClipEntry:
        for entry in self.entries:
            if entry.key == key:
                return entry
        raise ClipError(f"no clip {key!r} in the library; it has {len(self.entries)} clips, e.g. {self.entries[0].key}")

    def __len__(self) -> int:
        return len(self.entries)

"""The motion library: clips from folders, their features computed once and cached by file.

The bundled library has two sections, the clips composed for the robot (``composed``) and those
retargeted from public motion capture (``mocap``, see clips_mocap/README.md); a folder list may
name either section or any folder. Parsed and analysed clips are cached in memory by file
modification, and on disk (``$XDG_CACHE_HOME/dance/clips``) by the file's bytes, the robot's
joints and this package's source, so a large library loads in a fraction of its parse time.
"""

from __future__ import annotations

import functools
import hashlib
import os
import pickle
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dance_description import RobotDescription, load_robot
from motion_library.clip import Clip, load_clip
from motion_library.errors import ClipError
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

SECTIONS = {"composed": Path(__file__).resolve().parent / "clips", "mocap": Path(__file__).resolve().parent / "clips_mocap"}
DEFAULT_CLIPS = SECTIONS["composed"]
DEFAULT_SECTIONS = ("composed",)  # the mocap section is offered beside it on request (see the README's figures)


def resolve_folders(folders: list[str | Path] | None) -> list[Path]:
    """Folders of clip files: a section name (``composed``, ``mocap``) is the bundled one; an
    empty list or None is DEFAULT_SECTIONS."""
    names = list(folders) if folders else list(DEFAULT_SECTIONS)
    return [SECTIONS[str(f)] if str(f) in SECTIONS else Path(f) for f in names]


@functools.cache
def _source_digest() -> str:
    """What the cached features depend on besides the clip file: this package's code."""
    digest = hashlib.sha256()
    for name in ("clip.py", "features.py", "kinematics.py", "library.py"):
        digest.update((Path(__file__).resolve().parent / name).read_bytes())
    return digest.hexdigest()


def section_of(source: str) -> str:
    """The section a clip file is in: a bundled section's name, else its folder's name."""
    folder = Path(source).resolve().parent
    return next((name for name, path in SECTIONS.items() if path.resolve() == folder), folder.name)


@dataclass
class LibraryPart:
    """Some entries of a library, with its robot and kinematics (what the planner and perform use)."""

    entries: list[ClipEntry]
    robot: RobotDescription
    kinematics: Kinematics


def _cache_dir() -> Path:
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "dance" / "clips"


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
        self.folders = resolve_folders(folders)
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
                self._cache[path] = (stat.st_mtime, stat.st_size, self._load(path))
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

    def _load(self, path: Path) -> list[ClipEntry]:
        """The entries of the clip file at ``path``, from the disk cache when it has them."""
        data = path.read_bytes()
        joints = self.robot.joints
        table = repr((self.robot.name, joints.names, joints.lower.tolist(), joints.upper.tolist(), joints.rest.tolist()))
        key = hashlib.sha256(data + table.encode() + _source_digest().encode())
        cached = _cache_dir() / f"{key.hexdigest()}.pkl"
        try:
            entries = pickle.loads(cached.read_bytes())
            if isinstance(entries, list) and all(isinstance(e, ClipEntry) for e in entries):
                return [_with_source(e, str(path)) for e in entries]
        except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError, TypeError):
            pass  # no usable cache: parse and analyse
        entries = self._entries_of(load_clip(path, self.robot.joints))
        try:
            cached.parent.mkdir(parents=True, exist_ok=True)
            scratch = cached.with_suffix(f".{os.getpid()}.tmp")
            scratch.write_bytes(pickle.dumps(entries))
            scratch.replace(cached)
        except OSError:
            pass  # a read-only home: the cache is only a speed-up
        return entries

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

    def section(self, *names: str) -> LibraryPart:
        """The entries of the sections ``names`` (``composed``, ``mocap`` or a folder's name)."""
        return LibraryPart([e for e in self.entries if section_of(e.clip.source) in names], self.robot, self.kinematics)


def _with_source(entry: ClipEntry, source: str) -> ClipEntry:
    """``entry`` whose clip names ``source`` (the cache may hold a copy of the file from elsewhere)."""
    from dataclasses import replace

    return entry if entry.clip.source == source else replace(entry, clip=replace(entry.clip, source=source))

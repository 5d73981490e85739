"""The clip format: one YAML file a clip, in beat time, readable in a diff.

    name: arm_wave_left          # unique in the library; the file is <name>.yaml
    beats: 16                    # clip length in beats
    tempo_bpm: 110               # native tempo, the reference of the planner's 10 % warp rule
    tags: [arms, wave]
    mirrorable: true             # may be played left/right mirrored
    keyframes:                   # beat positions in [0, beats], increasing
      - {beat: 0, pose: {}}      # joints not named hold the rest pose
      - {beat: 2, pose: {l_shoulder_roll: 1.4, l_elbow: 0.6}}

Between keyframes every joint follows a PCHIP curve (piecewise cubic Hermite, shape
preserving): continuous in position and velocity, and it never overshoots its keyframes, so a
clip whose keyframes are inside the joint limits stays inside them everywhere, and a joint
at a local extremum comes to rest on its keyframe: the motion's beats fall on the keyframes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from scipy.interpolate import PchipInterpolator

from dance_description import JointTable
from motion_library.errors import ClipError

# libyaml's parser where PyYAML has it: the library's 46 files load in 0.1 s instead of 1.4 s
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
FIELDS = {"name", "beats", "tempo_bpm", "tags", "mirrorable", "keyframes", "description"}


@dataclass
class Clip:
    name: str
    beats: int
    tempo_bpm: float
    keyframe_beats: np.ndarray  # (k,) in beats
    keyframe_poses: np.ndarray  # (k, n_joints) rad, in the joint table's order
    joint_names: tuple[str, ...]
    tags: tuple[str, ...] = ()
    mirrorable: bool = False
    description: str = ""
    source: str = ""
    mirrored: bool = False
    _curve: PchipInterpolator | None = field(default=None, repr=False, compare=False)

    @property
    def duration(self) -> float:
        """Seconds at the native tempo."""
        return self.beats * 60.0 / self.tempo_bpm

    def curve(self) -> PchipInterpolator:
        if self._curve is None:
            self._curve = PchipInterpolator(self.keyframe_beats, self.keyframe_poses, axis=0, extrapolate=False)
        return self._curve

    def pose_at(self, beat: np.ndarray | float) -> np.ndarray:
        """Joint positions at beat times in [0, beats]; shape (..., n_joints)."""
        b = np.clip(np.asarray(beat, dtype=float), 0.0, float(self.beats))
        return np.asarray(self.curve()(b))

    def velocity_at(self, beat: np.ndarray | float) -> np.ndarray:
        """Joint velocities in rad per beat."""
        b = np.clip(np.asarray(beat, dtype=float), 0.0, float(self.beats))
        return np.asarray(self.curve().derivative()(b))

    def sample(self, tempo_bpm: float | None = None, rate_hz: float = 100.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The clip played at ``tempo_bpm`` (default: its own), sampled at ``rate_hz``.

        Returns
        -------
        tuple of np.ndarray
            Times (s), positions (rad) and velocities (rad/s), one row per sample.
        """
        tempo = self.tempo_bpm if tempo_bpm is None else float(tempo_bpm)
        if not np.isfinite(tempo) or tempo <= 0:
            raise ClipError(f"clip {self.name}: tempo must be a positive BPM, got {tempo_bpm}")
        seconds_per_beat = 60.0 / tempo
        times = np.arange(0.0, self.beats * seconds_per_beat + 1e-9, 1.0 / rate_hz)
        beats = times / seconds_per_beat
        return times, self.pose_at(beats), self.velocity_at(beats) / seconds_per_beat

    def mirror(self, joints: JointTable) -> Clip:
        if not self.mirrorable:
            raise ClipError(f"clip {self.name} is not mirrorable")
        return Clip(
            name=self.name,
            beats=self.beats,
            tempo_bpm=self.tempo_bpm,
            keyframe_beats=self.keyframe_beats.copy(),
            keyframe_poses=joints.mirror(self.keyframe_poses),
            joint_names=self.joint_names,
            tags=self.tags,
            mirrorable=True,
            description=self.description,
            source=self.source,
            mirrored=not self.mirrored,
        )

    @property
    def key(self) -> str:
        """The clip as the planner names it: ``name`` or ``name~mirrored``."""
        return f"{self.name}~mirrored" if self.mirrored else self.name


def _fail(source: str, where: str, problem: str) -> ClipError:
    return ClipError(f"{source}: {where}: {problem}")


def clip_from_dict(raw: Any, joints: JointTable, source: str = "<clip>") -> Clip:
    if not isinstance(raw, dict):
        raise _fail(source, "top level", "expected a mapping with name, beats, tempo_bpm and keyframes")
    unknown = set(raw) - FIELDS
    if unknown:
        raise _fail(source, ", ".join(sorted(unknown)), f"unknown field; the fields are {', '.join(sorted(FIELDS))}")
    for key in ("name", "beats", "tempo_bpm", "keyframes"):
        if key not in raw:
            raise _fail(source, key, "missing")
    name = raw["name"]
    if not isinstance(name, str) or not name or any(c in name for c in " /~"):
        raise _fail(source, "name", f"expected a non-empty name without spaces, '/' or '~', got {name!r}")
    beats = raw["beats"]
    if not isinstance(beats, int) or isinstance(beats, bool) or beats < 1:
        raise _fail(source, "beats", f"expected a whole number of beats >= 1, got {beats!r}")
    tempo = raw["tempo_bpm"]
    if not isinstance(tempo, (int, float)) or isinstance(tempo, bool) or not 30 <= tempo <= 300:
        raise _fail(source, "tempo_bpm", f"expected a tempo between 30 and 300 BPM, got {tempo!r}")
    tags = raw.get("tags", [])
    if not isinstance(tags, list) or not all(isinstance(t, str) for t in tags):
        raise _fail(source, "tags", "expected a list of strings")
    keyframes = raw["keyframes"]
    if not isinstance(keyframes, list) or not keyframes:
        raise _fail(source, "keyframes", "expected a non-empty list of {beat, pose}")
    times: list[float] = []
    poses: list[np.ndarray] = []
    for i, frame in enumerate(keyframes):
        where = f"keyframes[{i}]"
        if not isinstance(frame, dict) or "beat" not in frame:
            raise _fail(source, where, "expected a mapping with 'beat' and 'pose'")
        beat = frame["beat"]
        if not isinstance(beat, (int, float)) or isinstance(beat, bool) or not 0 <= beat <= beats:
            raise _fail(source, f"{where}.beat", f"expected a beat in [0, {beats}], got {beat!r}")
        if times and beat <= times[-1]:
            raise _fail(source, f"{where}.beat", f"beat {beat} is not after the previous keyframe's beat {times[-1]}")
        pose = frame.get("pose", {}) or {}
        if not isinstance(pose, dict):
            raise _fail(source, f"{where}.pose", "expected a mapping joint: radians")
        row = joints.rest.copy()
        for joint, value in pose.items():
            if joint not in joints.names:
                raise _fail(source, f"{where}.pose.{joint}", f"unknown joint; the robot's joints are {', '.join(joints.names)}")
            if not isinstance(value, (int, float)) or isinstance(value, bool) or not np.isfinite(value):
                raise _fail(source, f"{where}.pose.{joint}", f"expected a number of radians, got {value!r}")
            j = joints.names.index(joint)
            if not joints.lower[j] <= value <= joints.upper[j]:
                raise _fail(
                    source,
                    f"{where}.pose.{joint}",
                    f"{value} rad is outside the joint limits [{joints.lower[j]}, {joints.upper[j]}]",
                )
            row[j] = float(value)
        times.append(float(beat))
        poses.append(row)
    if times[0] != 0:
        times.insert(0, 0.0)
        poses.insert(0, joints.rest.copy())
    if times[-1] != beats:
        times.append(float(beats))
        poses.append(joints.rest.copy())
    return Clip(
        name=name,
        beats=beats,
        tempo_bpm=float(tempo),
        keyframe_beats=np.array(times),
        keyframe_poses=np.array(poses),
        joint_names=joints.names,
        tags=tuple(tags),
        mirrorable=bool(raw.get("mirrorable", False)),
        description=str(raw.get("description", "")),
        source=source,
    )


def load_clip(path: str | Path, joints: JointTable) -> Clip:
    """The clip in the YAML file at ``path``.

    Parameters
    ----------
    path : str or Path
        A clip file (name, beats, tempo_bpm, keyframes of beat and pose; see the package README).
    joints : JointTable
        The robot's joints: pose names are checked against it.

    Returns
    -------
    Clip

    Raises
    ------
    ClipError
        The file is missing or not YAML, a field is missing or of the wrong type, a joint is
        unknown, a position is outside its limits, beats do not increase, or the clip's name is
        not the file's.
    """
    path = Path(path)
    try:
        raw = yaml.load(path.read_text(), Loader=SAFE_LOADER)
    except OSError as error:
        raise ClipError(f"{path}: cannot read: {error.strerror}") from None
    except yaml.YAMLError as error:
        raise ClipError(f"{path}: malformed YAML: {error}") from None
    clip = clip_from_dict(raw, joints, str(path))
    if path.stem != clip.name:
        raise _fail(str(path), "name", f"{clip.name!r} differs from the file name {path.stem!r}")
    return clip


def clip_to_dict(clip: Clip, joints: JointTable) -> dict[str, Any]:
    """The YAML form, naming only joints that leave the rest pose."""
    frames = []
    for beat, pose in zip(clip.keyframe_beats, clip.keyframe_poses):
        named = {n: round(float(v), 4) for n, v, r in zip(joints.names, pose, joints.rest) if abs(v - r) > 1e-6}
        frames.append({"beat": int(beat) if float(beat).is_integer() else float(beat), "pose": named})
    out: dict[str, Any] = {"name": clip.name, "beats": clip.beats, "tempo_bpm": clip.tempo_bpm}
    if clip.description:
        out["description"] = clip.description
    out.update({"tags": list(clip.tags), "mirrorable": clip.mirrorable, "keyframes": frames})
    return out

"""A BVH take into clips the robot can dance: skeleton, motion beats, bars, retargeting, physics.

1. the skeleton's landmarks, axes and unit (skeleton.py);
2. the motion's own beats (speed minima of the human's landmarks) give its tempo and the beat
   grid (a tempo the user gives replaces the motion's);
3. the whole take is retargeted once (retarget.py), so clips join where the take did;
4. it is cut at beats into clips of ``bars_per_clip`` bars of four, each named after the file
   and its bar range, with keyframes at ``KEYS_PER_BEAT`` a beat (the dancer's texture between
   beats stays), read through a time warp within each beat that slows the motion at every count
   to ``1 - dwell`` of the dancer's speed and hurries it between (``count_time``): a dancer's
   speed minima fall on the counts less often than every count, and the Beat Alignment Score
   (and the planner's prediction of it) asks for a stop at each;
5. each clip, and its mirror, is played in MuJoCo at its tempo and 10 % either side; one that
   falls, slides or exceeds the servos' speed is retargeted again with more balance weight and
   less amplitude (and at last with both feet planted), and only a clip that passes is kept.
The report says, per clip, what it had to give up: the attempt that passed and the mean angle
between the robot's and the human's limb directions.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import scipy.ndimage
import scipy.signal

from dance_description import RobotDescription
from motion_library.clip import Clip
from motion_library.errors import BvhError
from motion_library.features import predicted_alignment
from motion_library.library import ClipEntry, analyse
from motion_library.mocap.bvh import Bvh, read_bvh
from motion_library.mocap.retarget import Retargeter
from motion_library.mocap.skeleton import Skeleton, find_skeleton

KEYS_PER_BEAT = 8
BEATS_PER_BAR = 4
TEMPO_RANGE = (60.0, 180.0)  # BPM a dance take's beat is looked for in
TEMPO_PREFERENCE = 110.0
CHECK_TEMPI = (1.0, 0.9, 1.1)
ATTEMPTS = ((1.0, 1.0, False), (1.0, 1.0, True), (0.8, 3.0, True), (0.6, 10.0, True))  # amplitude, balance, feet planted
LEAD_IN = 1.0  # s retargeted before a clip that is retried alone, so it starts from where the take was
# the motion's speed at a count, as a share of the dancer's, is 1 - DWELL, and 1 + DWELL halfway
# between two counts (motion_library/README.md: the predicted alignment and physics at each value)
DWELL = 0.6


@dataclass
class ClipResult:
    name: str
    bars: tuple[int, int]  # first and last bar, from 1
    passed: bool
    attempt: int  # index into ATTEMPTS of the attempt that passed (or the last tried)
    amplitude: float
    planted: bool
    direction_error_deg: float  # mean angle between the robot's and the human's limb directions
    first_direction_error_deg: float  # the same at the first attempt
    rest_direction_error_deg: float  # the same for the robot standing still (the chance level)
    problems: list[str] = field(default_factory=list)
    predicted_alignment: float = 0.0  # the Beat Alignment Score predicted at its tempo (features.predicted_alignment)
    dwell: float = 0.0  # the count_time warp it was written with


@dataclass
class ImportReport:
    source: str
    skeleton: str  # how the landmarks were found
    unit: str
    frames: int
    frame_rate: float
    tempo_bpm: float
    tempo_from: str  # "motion" or "user"
    bars: int  # whole bars in the take
    dwell: float = DWELL  # the time warp at the counts (0: the take's own timing)
    clips: list[ClipResult] = field(default_factory=list)

    @property
    def written(self) -> list[ClipResult]:
        return [c for c in self.clips if c.passed]

    def to_dict(self) -> dict[str, Any]:
        out = asdict(self)
        out["clips_written"] = len(self.written)
        out["bars_in_clips"] = sum(c.bars[1] - c.bars[0] + 1 for c in self.written)
        return out


def motion_speed(points: dict[str, np.ndarray], rate: float) -> np.ndarray:
    stacked = np.stack([points[k] for k in sorted(points)], axis=1)
    speed = np.linalg.norm(np.diff(stacked, axis=0), axis=-1).mean(axis=1) * rate
    return scipy.ndimage.gaussian_filter1d(np.r_[speed[:1], speed], max(1.0, rate / 30.0), mode="nearest")


def motion_tempo(speed: np.ndarray, rate: float) -> float:
    """The beat period's tempo (BPM): the autocorrelation peak of the speed within TEMPO_RANGE,
    weighed toward TEMPO_PREFERENCE (an octave either side counts half)."""
    x = speed - speed.mean()
    ac = np.correlate(x, x, mode="full")[x.size - 1:]
    lags = np.arange(ac.size)
    with np.errstate(divide="ignore"):
        bpm = np.where(lags > 0, 60.0 * rate / np.maximum(lags, 1), np.inf)
    usable = (bpm >= TEMPO_RANGE[0]) & (bpm <= TEMPO_RANGE[1])
    if not usable.any() or ac[0] <= 0:
        raise BvhError("the take is too short to find the motion's tempo; give --bpm")
    weight = np.exp(-0.5 * (np.log2(np.where(usable, bpm, 1.0) / TEMPO_PREFERENCE) / 1.0) ** 2)
    score = np.where(usable, ac / ac[0] * weight, -np.inf)
    lag = int(np.argmax(score))
    if 1 <= lag < ac.size - 1:  # the peak between lags, by a parabola
        a, b, c = ac[lag - 1], ac[lag], ac[lag + 1]
        lag_f = lag + (0.5 * (a - c) / (a - 2 * b + c) if a - 2 * b + c < 0 else 0.0)
    else:
        lag_f = float(lag)
    return float(60.0 * rate / lag_f)


def beat_grid(speed: np.ndarray, rate: float, period: float) -> np.ndarray:
    """Beat times (s) every ``period`` s, in the phase where the motion's speed minima fall."""
    minima, _ = scipy.signal.find_peaks(-speed, prominence=0.05 * (speed.max() - speed.min() + 1e-12))
    times = minima / rate
    if times.size == 0:
        phase = 0.0
    else:
        angles = 2 * np.pi * (times % period) / period
        phase = float(np.angle(np.mean(np.exp(1j * angles))) % (2 * np.pi)) * period / (2 * np.pi)
    duration = (speed.size - 1) / rate
    return np.arange(phase, duration + 1e-9, period)


def _clip_name(stem: str, first_bar: int, last_bar: int) -> str:
    return f"{re.sub(r'[^A-Za-z0-9_]+', '_', stem).strip('_').lower()}_bars_{first_bar:03d}_{last_bar:03d}"


def count_time(beat: np.ndarray, dwell: float) -> np.ndarray:
    """The take's time (in beats from the clip's start) that clip beat ``beat`` shows: within each
    beat x -> x - dwell sin(2 pi x) / (2 pi), so the motion runs at 1 - dwell of the dancer's speed on
    a count and 1 + dwell halfway between, every count stays where the take has it, and the warp is
    smooth (its rate is 1 - dwell cos(2 pi x))."""
    whole = np.floor(beat)
    x = beat - whole
    return whole + x - dwell * np.sin(2.0 * np.pi * x) / (2.0 * np.pi)


def _keyframes(positions: np.ndarray, rate: float, start: float, period: float, beats: int, dwell: float) -> np.ndarray:
    """Keyframes every 1/KEYS_PER_BEAT beat from ``start``, through ``count_time``. The motion is
    first smoothed over one keyframe spacing: the IK's speed limits leave corners that the clip's
    monotone cubic would otherwise turn into speed peaks above the limits."""
    positions = scipy.ndimage.gaussian_filter1d(positions, rate * period / KEYS_PER_BEAT, axis=0, mode="nearest")
    times = np.arange(positions.shape[0]) / rate
    at = start + count_time(np.arange(beats * KEYS_PER_BEAT + 1) / KEYS_PER_BEAT, dwell) * period
    return np.column_stack([np.interp(at, times, positions[:, j]) for j in range(positions.shape[1])])


class Importer:
    """The robot's retargeter and physics check, reused for every take."""

    def __init__(self, robot: RobotDescription, check: bool = True) -> None:
        self.robot = robot
        self.retargeter = Retargeter(robot)
        self.check = check
        self._sim: Any = None

    def _passes(self, entry: ClipEntry) -> list[str]:
        """What fails when ``entry``'s clip and its mirror are danced at its tempo and 10 % either side."""
        from motion_library.feasibility import check_clip
        from servo_driver.mujoco_backend import MujocoBackend

        if self._sim is None:
            self._sim = MujocoBackend(robot=self.robot)
            self._sim.connect()
        problems = []
        clip = entry.clip
        for name, variant in (("", entry), ("mirror ", analyse(clip.mirror(self.robot.joints), self.retargeter_kinematics))):
            for factor in CHECK_TEMPI:
                result = check_clip(variant, self.robot, self._sim, tempo_bpm=clip.tempo_bpm * factor)
                problems += [f"{name}at {factor:.0%} tempo: {p}" for p in result.problems]
        return problems

    @property
    def retargeter_kinematics(self) -> Any:
        from motion_library.kinematics import Kinematics

        if not hasattr(self, "_kinematics"):
            self._kinematics = Kinematics(self.robot)
        return self._kinematics

    def run(self, path: str | Path, out: Path | None = None, bpm: float | None = None, mapping: str | Path | None = None,
            bars_per_clip: int = 4, name: str | None = None, progress: Callable[[str], None] | None = None,
            dwell: float = DWELL) -> tuple[list[Clip], ImportReport]:
        """The clips of the take at ``path`` and the import report.

        Parameters
        ----------
        path : str or Path
            A BVH take.
        out : Path, optional
            A folder to write the clips that pass to, as YAML.
        bpm : float, optional
            The motion's tempo (20..300 BPM); default: from its kinematic beats.
        mapping : str or Path, optional
            A landmark mapping file (see ``find_skeleton``).
        bars_per_clip : int
            Bars of four beats per clip.
        name : str, optional
            The clips' name stem (default: the file's stem).
        progress : callable, optional
            Called with a line per stage and per clip.
        dwell : float
            0 <= dwell < 1: how much the motion slows at each count (``count_time``); 0 keeps the
            take's own timing.

        Returns
        -------
        tuple
            The clips that passed the physics check (and their mirrors did), and the ImportReport:
            per clip the attempt that passed, the amplitude and whether the feet were planted, and
            the mean direction error (deg) against the human, first and last, and standing still.

        Raises
        ------
        BvhError
            See ``read_bvh`` and ``find_skeleton``; a tempo outside 20..300 BPM; a dwell outside
            [0, 1); a take shorter than one clip.
        """
        say = progress or (lambda _: None)
        if isinstance(dwell, bool) or not isinstance(dwell, (int, float)) or not 0.0 <= dwell < 1.0:
            raise BvhError(f"--dwell {dwell!r}: expected a number from 0 (the take's own timing) to below 1")
        path = Path(path)
        bvh = read_bvh(path)
        skeleton = find_skeleton(bvh, str(path), mapping)
        points = skeleton.positions(bvh)
        rate = bvh.frame_rate
        speed = motion_speed(points, rate)
        if bpm is not None and not 20.0 <= bpm <= 300.0:
            raise BvhError(f"--bpm {bpm}: expected a tempo between 20 and 300 BPM")
        tempo = float(bpm) if bpm is not None else motion_tempo(speed, rate)
        period = 60.0 / tempo
        beats = beat_grid(speed, rate, period)
        clip_beats = bars_per_clip * BEATS_PER_BAR
        whole_bars = max(0, (beats.size - 1) // BEATS_PER_BAR)
        report = ImportReport(source=str(path), skeleton=skeleton.method, unit=skeleton.unit, frames=len(bvh.frames),
                              frame_rate=rate, tempo_bpm=round(tempo, 2), tempo_from="user" if bpm is not None else "motion",
                              bars=whole_bars, dwell=float(dwell))
        if beats.size < clip_beats + 1:
            raise BvhError(f"{path}: {len(bvh.frames) / rate:.1f} s of motion is shorter than one clip of {clip_beats} beats "
                           f"at {tempo:.0f} BPM")
        say(f"{path.name}: {skeleton.method}, {skeleton.unit}; {tempo:.1f} BPM from the {report.tempo_from}; "
            f"{whole_bars} bars; retargeting {len(bvh.frames)} frames")
        whole = self.retargeter.retarget(points, rate)
        stem = name or path.stem
        clips: list[Clip] = []
        for first in range(0, beats.size - clip_beats, clip_beats):
            start, bar = beats[first], first // BEATS_PER_BAR + 1
            clip_name = _clip_name(stem, bar, bar + bars_per_clip - 1)
            clip, result = self._clip(clip_name, bvh, skeleton, whole, start, period, clip_beats, path, (bar, bar + bars_per_clip - 1),
                                      float(dwell))
            report.clips.append(result)
            say(f"  {clip_name}: {'ok' if result.passed else 'dropped'} (attempt {result.attempt + 1}, "
                f"direction error {result.direction_error_deg:.0f} deg){'; ' + result.problems[0] if result.problems else ''}")
            if result.passed:
                clips.append(clip)
        if out is not None:
            write_clips(clips, self.robot, out, path.name)
        return clips, report

    def _clip(self, clip_name: str, bvh: Bvh, skeleton: Skeleton, whole: Any, start: float, period: float, beats: int,
              path: Path, bars: tuple[int, int], dwell: float) -> tuple[Clip, ClipResult]:
        rate = bvh.frame_rate
        first_error = float(np.degrees(whole.window_error(start, start + beats * period, rate)))
        rest_error = float(np.degrees(whole.window_error(start, start + beats * period, rate, rest=True)))
        retargeted: dict[int, tuple[np.ndarray, float, float]] = {}
        # the full dwell with every attempt first; where the servos' speed cannot follow its hurry
        # between the counts, half of it, and at last the take's own timing
        for dwell_tried in dict.fromkeys((dwell, dwell / 2, 0.0)):
            for attempt, (amplitude, _balance, planted) in enumerate(ATTEMPTS):
                if attempt not in retargeted:
                    retargeted[attempt] = self._retargeted(attempt, bvh, skeleton, whole, start, period, beats, first_error)
                positions, offset, error = retargeted[attempt]
                keys = _keyframes(positions, rate, start - offset, period, beats, dwell_tried)
                keys = np.clip(keys, self.robot.joints.lower, self.robot.joints.upper)
                clip = Clip(name=clip_name, beats=beats, tempo_bpm=round(60.0 / period, 2),
                            keyframe_beats=np.arange(keys.shape[0]) / KEYS_PER_BEAT, keyframe_poses=keys,
                            joint_names=self.robot.joints.names, tags=("mocap", "imported"), mirrorable=True,
                            description=f"retargeted from {path.name}, bars {bars[0]}-{bars[1]}"
                                        + (f", amplitude {amplitude:.0%}" if amplitude < 1 else "") + (", feet planted" if planted else "")
                                        + (f", slowed to {1 - dwell_tried:.0%} on the counts" if dwell_tried > 0 else ""))
                entry = analyse(clip, self.retargeter_kinematics)
                problems = self._passes(entry) if self.check else []
                profile = entry.speed_profile
                assert profile is not None  # analyse computes it
                alignment = round(predicted_alignment(profile, 60.0 / clip.tempo_bpm), 4)
                result = ClipResult(clip_name, bars, not problems, attempt, amplitude, planted, error, first_error, rest_error,
                                    problems[:3], alignment, dwell_tried)
                if not problems:
                    return clip, result
        return clip, result

    def _retargeted(self, attempt: int, bvh: Bvh, skeleton: Skeleton, whole: Any, start: float, period: float, beats: int,
                    first_error: float) -> tuple[np.ndarray, float, float]:
        """(joint positions, their start in the take (s), direction error (deg)) of ``ATTEMPTS[attempt]``."""
        if attempt == 0:
            return whole.positions, 0.0, first_error
        # this clip alone, from a second before it, with more balance and less amplitude
        amplitude, balance, planted = ATTEMPTS[attempt]
        rate = bvh.frame_rate
        lo = max(0, int((start - LEAD_IN) * rate))
        hi = min(len(bvh.frames), int((start + beats * period) * rate) + 2)
        piece = Bvh(bvh.joints, bvh.frames[lo:hi], bvh.frame_time)
        again = self.retargeter.retarget(skeleton.positions(piece), rate, amplitude, balance, planted)
        offset = lo / rate
        return again.positions, offset, float(np.degrees(again.window_error(start - offset, start - offset + beats * period, rate)))


def write_clips(clips: list[Clip], robot: RobotDescription, folder: Path, source: str) -> list[Path]:
    import yaml

    from motion_library.clip import clip_to_dict

    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for clip in clips:
        path = folder / f"{clip.name}.yaml"
        path.write_text(f"# retargeted by dance import-bvh from {source}\n"
                        + yaml.safe_dump(clip_to_dict(clip, robot.joints), sort_keys=False, default_flow_style=None, width=200))
        written.append(path)
    return written

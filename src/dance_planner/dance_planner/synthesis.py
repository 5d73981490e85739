"""Trajectory synthesis: the chosen clips warped beat by beat onto the music's beats.

Music-beat phase b(t) is a monotone cubic (PCHIP) through (beat time, beat index), so clip beat
k lands exactly on music beat k of its segment and the warp is smooth (C1) even where the
tempo drifts. At level 1/2 a clip beat spans two music beats, at level 2 half a beat (the clip
loops). At each segment boundary the pose jump from one clip's end to the next one's start is
blended out after the boundary (the offset decays by a quintic smoothstep over BLEND_BEATS), so
position is continuous (beats left between two segments hold the last pose); a large jump gets a
longer blend, so that the blend alone uses at most half the speed limit. Each clip lands still on
its segment's first and last beats (Placement.pose). beat_snap.py then moves the motion beats
onto the music's. Before the first segment the robot eases from its rest pose (the
trajectory may start before the music: ``preroll``); after the last it eases back. Any sample that would leave the joint limits is clamped and any speed
over the limit is reported: the plan's notes say what synthesis had to change.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import PchipInterpolator

from dance_description import JointTable
from motion_library.clip import Clip

BLEND_BEATS = 1.0  # shortest boundary blend; longer when the jump needs it to stay under the speed limit
EASE_BEATS = 2.0
LANDING_BEATS = 1.0  # over which a clip slows to land still on its segment's first and last beats
BLEND_SPEED_SHARE = 0.5  # of the speed limit a blend's own motion may use; the clip uses the rest
SMOOTHSTEP_PEAK = 1.875  # peak slope of the quintic smoothstep


@dataclass
class Placement:
    """One clip placed on one segment."""

    clip: Clip
    level: float  # 1, 0.5 (half time) or 2 (double time)
    first_beat: int  # index of the segment's first beat in the song's beats
    n_beats: int

    def pose(self, local_beat: np.ndarray) -> np.ndarray:
        """Joint positions at the segment's music beats ``local_beat``: the clip, landing still on
        the segment's first and last beats. A clip's first and last keyframes may be passed through
        at speed (clips loop); between two clips that is a kink in the motion, and a kink is where
        no speed minimum, no motion beat, lies on the beat. The velocity there is taken out over
        LANDING_BEATS (a cubic that leaves the poses at both ends)."""
        local_beat = np.asarray(local_beat, dtype=float)
        n, eps = float(self.n_beats), 1e-3
        start_v = (self._clip_pose(np.array([eps])) - self._clip_pose(np.array([0.0])))[0] / eps
        end_v = (self._clip_pose(np.array([n - eps])) - self._clip_pose(np.array([n - 2 * eps])))[0] / eps
        x = np.clip(local_beat / LANDING_BEATS, 0.0, 1.0)
        y = np.clip((local_beat - n) / LANDING_BEATS + 1.0, 0.0, 1.0)
        start = LANDING_BEATS * x * (1.0 - x) ** 2
        end = LANDING_BEATS * y**2 * (y - 1.0)
        return self._clip_pose(local_beat) - start[:, None] * start_v[None, :] - end[:, None] * end_v[None, :]

    def _clip_pose(self, local_beat: np.ndarray) -> np.ndarray:
        return np.asarray(self.clip.pose_at(_clip_beat(self.level, local_beat, self.clip.beats)))


@dataclass
class Synthesis:
    times: np.ndarray  # s from the first audio sample
    positions: np.ndarray  # (T, J)
    velocities: np.ndarray  # (T, J)
    motion_beats: np.ndarray  # s: where the clips' whole beats land
    preroll: float = 0.0  # s the trajectory starts before the first audio sample (times[0] = -preroll)
    notes: list[str] = field(default_factory=list)
    clamped_samples: int = 0
    peak_speed_ratio: float = 0.0  # of the joint velocity limit


def _smoothstep(s: np.ndarray) -> np.ndarray:
    s = np.clip(s, 0.0, 1.0)
    return s * s * s * (10 - 15 * s + 6 * s * s)


def _clip_beat(level: float, b: np.ndarray, clip_beats: int) -> np.ndarray:
    if level == 0.5:
        return b / 2.0
    if level == 2.0:
        looped = np.mod(2.0 * b, clip_beats)
        return np.where((looped == 0.0) & (b > 0.0), float(clip_beats), looped)  # the end is the end, not the start
    return b


def _blend_seconds(jump: np.ndarray, joints: JointTable, minimum: float) -> float:
    needed = SMOOTHSTEP_PEAK * np.abs(jump) / (BLEND_SPEED_SHARE * joints.velocity_limit)
    return float(max(minimum, needed.max()))


def synthesize(beats: np.ndarray, placements: list[Placement], joints: JointTable, rate_hz: float,
               duration: float) -> Synthesis:
    beats = np.asarray(beats, dtype=float)
    if beats.size < 2:
        raise ValueError("synthesis needs at least two beats")
    period = float(np.median(np.diff(beats)))
    knots_t = np.concatenate([[beats[0] - period * 64], beats, [beats[-1] + period * 64]])
    knots_b = np.concatenate([[-64.0], np.arange(beats.size, dtype=float), [beats.size - 1 + 64.0]])
    phase = PchipInterpolator(knots_t, knots_b)
    ease = EASE_BEATS * period
    preroll = 0.0
    if placements:
        first_pose = placements[0].clip.pose_at(0.0)
        ease = _blend_seconds(first_pose - joints.rest, joints, ease)
        preroll = max(0.0, ease - float(beats[placements[0].first_beat]))
    times = np.arange(-preroll, duration + 1e-9, 1.0 / rate_hz)
    song_beat = phase(times)
    positions = np.tile(joints.rest, (times.size, 1))
    notes: list[str] = []
    motion_beats = []
    previous_end: np.ndarray | None = None
    previous_last = 0
    for n, place in enumerate(placements):
        a, z = place.first_beat, place.first_beat + place.n_beats
        local = song_beat - a
        inside = (song_beat >= a) & (song_beat < z)
        if n == len(placements) - 1:
            inside |= (song_beat >= a) & (song_beat <= z)
        pose = place.pose(local[inside])
        if previous_end is not None:
            # beats between two segments (segments start on bar lines: in 3/4 or 5/4 sixteen
            # beats leave a remainder) hold the last clip's end pose; the blend below leaves it
            gap = (song_beat >= previous_last) & (song_beat < a)
            positions[gap] = previous_end
            offset = previous_end - place.clip.pose_at(0.0)
            blend = _blend_seconds(offset, joints, BLEND_BEATS * period) / period
            if blend > BLEND_BEATS + 1e-9:
                notes.append(f"segment {n}: the jump from the previous clip is blended over {blend:.1f} beats")
            pose = pose + (1.0 - _smoothstep(local[inside] / blend))[:, None] * offset[None, :]
        positions[inside] = pose
        previous_last = z
        previous_end = place.pose(np.array([float(place.n_beats)]))[0]
        whole = np.arange(place.n_beats)
        clip_whole = _clip_beat(place.level, whole.astype(float), place.clip.beats)
        on_clip_beat = np.abs(clip_whole - np.round(clip_whole)) < 1e-9
        motion_beats.extend(beats[np.minimum(a + whole[on_clip_beat], beats.size - 1)])
    if placements:
        first, last = placements[0], placements[-1]
        start_t = beats[first.first_beat]
        lead = times < start_t
        weight = _smoothstep((times[lead] - (start_t - ease)) / ease)
        positions[lead] = joints.rest + weight[:, None] * (first.clip.pose_at(0.0) - joints.rest)
        end_b = last.first_beat + last.n_beats
        tail = song_beat > end_b
        assert previous_end is not None
        out = _blend_seconds(joints.rest - previous_end, joints, EASE_BEATS * period) / period
        weight = _smoothstep((song_beat[tail] - end_b) / out)
        positions[tail] = previous_end + weight[:, None] * (joints.rest - previous_end)
    clamped = np.clip(positions, joints.lower, joints.upper)
    clamped_samples = int(np.sum(np.any(np.abs(clamped - positions) > 1e-9, axis=1)))
    if clamped_samples:
        notes.append(f"{clamped_samples} samples clamped to the joint limits in transitions")
    velocities = np.gradient(clamped, 1.0 / rate_hz, axis=0)
    ratio = np.abs(velocities) / joints.velocity_limit[None, :]
    peak = float(ratio.max()) if ratio.size else 0.0
    if peak > 1.0:
        worst = times[int(np.argmax(ratio.max(axis=1)))]
        notes.append(f"peak speed {peak:.0%} of the joint speed limit at t={worst:.2f} s: the executor slows it")
    return Synthesis(times, clamped, velocities, np.array(motion_beats), preroll, notes, clamped_samples, peak)

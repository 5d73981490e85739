"""Beat snapping: the synthesized trajectory re-timed so that its motion beats land on the music's.

Synthesis puts each clip's keyframes on the music's beats, but what a viewer sees as the beat
(and what the Beat Alignment Score measures) is where the motion's speed is least: interpolation,
boundary blends and a clip's own phrasing move those minima tens of milliseconds off the
keyframes. As in motion-beat analysis for rhythmic motion synthesis (Kim et al. 2003; Shiratori
et al. 2006), the motion beats found near music beats (within SNAP_REACH, motion_library's
speed_minima of the robot's 3-D points) are matched to them, and one smooth monotone time warp
(PCHIP through the matches, the identity before the first and after the last) moves each onto
its beat. The warp is re-estimated on its own result (SNAP_ROUNDS), as smoothing shifts minima a
little when the speed profile around them is stretched.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.interpolate import PchipInterpolator

from dance_description import JointTable
from dance_planner.synthesis import Synthesis
from motion_library.features import motion_beat_times
from motion_library.kinematics import Kinematics

SNAP_REACH = 0.25  # of a beat: further, a speed minimum belongs to a hold or an off-beat move
SNAP_PROMINENCE = 0.02  # of the song's speed range: a ripple in a steady sweep is not a beat
SNAP_ROUNDS = 2
MAX_STRETCH = 0.15  # the warp's slope stays within 1 +- this (the planner's tempo warp is 10 %): moves keep their dynamics


def matches(music_beats: np.ndarray, motion_beats: np.ndarray, reach: float) -> tuple[np.ndarray, np.ndarray]:
    """(music beats, motion beats) paired one to one: each music beat with its nearest motion beat
    within ``reach`` s, a motion beat kept only for the music beat it is nearest to."""
    if motion_beats.size == 0 or music_beats.size == 0:
        return np.zeros(0), np.zeros(0)
    nearest = np.abs(music_beats[:, None] - motion_beats[None, :]).argmin(axis=1)
    distance = np.abs(motion_beats[nearest] - music_beats)
    keep = distance <= reach
    for m in np.unique(nearest[keep]):
        rivals = np.flatnonzero(keep & (nearest == m))
        keep[rivals[rivals != rivals[np.argmin(distance[rivals])]]] = False
    return music_beats[keep], motion_beats[nearest[keep]]


def snap_to_beats(synthesis: Synthesis, music_beats: np.ndarray, kinematics: Kinematics, joints: JointTable) -> Synthesis:
    """``synthesis`` re-timed so that its motion beats near music beats land on them."""
    beats = np.asarray(music_beats, dtype=float)
    if beats.size < 2:
        return synthesis
    beat = float(np.median(np.diff(beats)))
    reach = SNAP_REACH * beat
    times, positions = synthesis.times, synthesis.positions
    snapped = positions
    warp = times.copy()
    speed_ratio = (np.abs(np.gradient(positions, times, axis=0)) / joints.velocity_limit[None, :]).max(axis=1)
    for _ in range(SNAP_ROUNDS):
        found = motion_beat_times(times, snapped, kinematics, SNAP_PROMINENCE)
        targets, sources = matches(beats, found, reach)
        if targets.size < 2:
            break
        # this round moves the current motion beats onto the beats: compose with the warp so far
        current = np.interp(warp, times, speed_ratio) * np.gradient(warp, times)
        step = _warp(times, targets, sources, beat, current)
        warp = np.interp(step, times, warp)
        snapped = np.column_stack([np.interp(warp, times, positions[:, j]) for j in range(positions.shape[1])])
    if snapped is positions:
        return synthesis
    velocities = np.gradient(snapped, times, axis=0)
    peak = float((np.abs(velocities) / joints.velocity_limit[None, :]).max())
    notes = list(synthesis.notes)
    shift = np.abs(warp - times)
    notes.append(f"beat snapping moved the motion by up to {shift.max() * 1000:.0f} ms (median {np.median(shift) * 1000:.0f} ms)")
    if peak > 1.0 + 1e-3 and peak > synthesis.peak_speed_ratio + 1e-3:
        notes.append(f"peak speed {peak:.0%} of the joint speed limit after beat snapping: the executor slows it")
    return replace(synthesis, positions=snapped, velocities=velocities, notes=notes, peak_speed_ratio=peak)


def _warp(times: np.ndarray, targets: np.ndarray, sources: np.ndarray, beat: float,
          speed_ratio: np.ndarray | None = None) -> np.ndarray:
    """phi(times) = times + shift: shift(target) = source - target at each match, a monotone cubic
    (PCHIP, so never beyond the matched shifts) between matches, back to zero over a beat where
    matches are more than two beats apart and at both ends; phi's slope within 1 +- MAX_STRETCH
    (a match that would stretch a move more snaps part of the way), and where ``speed_ratio`` (the peak joint
    speed over the limit at each time) is given, no faster than the speed limit where it was not
    over it already."""
    knots_t, knots_s = [float(times[0])], [0.0]
    for t, shift in zip(targets, sources - targets):
        if t - knots_t[-1] > 2.0 * beat:
            if knots_s[-1] != 0.0:
                knots_t.append(knots_t[-1] + beat)
                knots_s.append(0.0)
            knots_t.append(float(t) - beat)
            knots_s.append(0.0)
        if t - knots_t[-1] > 1e-6:
            knots_t.append(float(t))
            knots_s.append(float(shift))
    if knots_s[-1] != 0.0 and times[-1] - knots_t[-1] > beat:
        knots_t.append(knots_t[-1] + beat)
        knots_s.append(0.0)
    knots_t.append(float(times[-1]))
    knots_s.append(0.0)
    t_k, s_k = np.array(knots_t), np.array(knots_s)
    rising = np.concatenate([[True], np.diff(t_k) > 1e-6])
    t_k, s_k = t_k[rising], s_k[rising]
    while True:
        phi = times + np.asarray(PchipInterpolator(t_k, s_k)(times))
        slope = np.gradient(phi, times)
        excess = np.abs(slope - 1.0) - MAX_STRETCH
        if speed_ratio is not None:
            before = np.interp(phi, times, speed_ratio)
            excess = np.maximum(excess, before * slope - np.maximum(1.0, before))
        worst = int(np.argmax(excess))
        if excess[worst] <= 0.0 or t_k.size <= 2:
            return phi
        # the matched knot nearest the worst stretch snaps halfway, or not at all once its shift
        # is under 2 ms (a zero knot is not a match)
        matched = np.flatnonzero(s_k != 0.0)
        if matched.size == 0:
            return times.copy()
        k = matched[np.argmin(np.abs(t_k[matched] - times[worst]))]
        s_k[k] = 0.5 * s_k[k] if abs(s_k[k]) > 2e-3 else 0.0

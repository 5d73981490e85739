"""Measured quality of a performance, on the simulated (or measured) joint positions.

bas, as Bailando and EDGE compute it: motion beats are the local minima of the mean 3-D joint
speed at 60 fps smoothed by a Gaussian of sigma 5 frames (motion_library.features.motion_beat_times);
bas is the mean over music beats of exp(-d^2 / (2 * 3^2)), d the distance in frames to the
nearest motion beat.

beat_offset_ms measures sync, not choreography: it is taken at the music beats the plan accents
(the commanded motion has a motion beat within ACCENT_WINDOW of the music beat; a move that
sweeps across two beats accents only one of them), as the distance from the music beat to the
nearest measured motion beat. The fraction of accented beats is reported beside it. The lag is
the median of measured minus commanded motion beat over the accented beats: what `dance
calibrate` compensates.

Against reference beats (the truth of the song, ``against_reference``), every reference beat of
the danced span counts: bas, the offset to the nearest measured motion beat (median, p95), the
hit rate (a motion beat within HIT_WINDOW), and bas's chance level: the same motion beats
shifted by a random fraction of a beat, the mean over CHANCE_DRAWS shifts. bas and the hit rate
are recalls (each music beat looks for a motion beat), so a motion that stops more often scores
higher on both; the precision (of the motion beats in the span, the share within HIT_WINDOW of a
reference beat, with its chance level under the same shifts) and the density (motion beats a
reference beat) tell a better-timed dance from a denser one.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from motion_library.features import beat_alignment_score


def beat_alignment(music_beats: np.ndarray, beats_of_motion: np.ndarray) -> tuple[float, np.ndarray]:
    """(bas, offsets in s) of music beats against motion beats."""
    if beats_of_motion.size == 0 or music_beats.size == 0:
        return 0.0, np.full(music_beats.size, np.inf)
    offsets = _nearest(music_beats, beats_of_motion) - music_beats
    return beat_alignment_score(offsets), offsets


ACCENT_WINDOW = 0.1  # s


def _nearest(targets: np.ndarray, points: np.ndarray) -> np.ndarray:
    """For each target, the nearest of ``points`` (inf where there are none)."""
    if points.size == 0:
        return np.full(targets.size, np.inf)
    return points[np.abs(targets[:, None] - points[None, :]).argmin(axis=1)]


def sync_offsets(music_beats: np.ndarray, commanded_beats: np.ndarray, measured_beats: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(offsets in s of the measured motion at the accented music beats, their commanded-to-measured lags)."""
    commanded = _nearest(music_beats, commanded_beats)
    accented = np.abs(commanded - music_beats) <= ACCENT_WINDOW
    beats, commanded = music_beats[accented], commanded[accented]
    measured = _nearest(beats, measured_beats)
    return measured - beats, measured - commanded


HIT_WINDOW = 0.07  # s, mir_eval's F-measure window
CHANCE_DRAWS = 200


def against_reference(reference: np.ndarray, start: float, end: float, measured_beats: np.ndarray,
                      seed: int = 0) -> dict[str, Any]:
    """bas, offsets, hit rate and bas's chance level of the measured motion against the reference
    beats in [start, end) (s, music time)."""
    beats = reference[(reference >= start) & (reference < end)]
    bas, offsets = beat_alignment(beats, measured_beats)
    abs_ms = np.abs(offsets) * 1000.0
    period = float(np.median(np.diff(reference))) if reference.size > 1 else 0.5
    rng = np.random.default_rng(seed)
    shifts = rng.uniform(-period / 2, period / 2, CHANCE_DRAWS)
    chance = [beat_alignment(beats, measured_beats + shift)[0] for shift in shifts]
    inside = measured_beats[(measured_beats >= start) & (measured_beats < end)]
    finite = abs_ms[np.isfinite(abs_ms)]
    return {"beats": int(beats.size), "bas": float(bas), "bas_chance": float(np.mean(chance)) if beats.size else 0.0,
            "beat_offset_ms": {"median": float(np.median(finite)) if finite.size else None,
                               "p95": float(np.percentile(finite, 95)) if finite.size else None},
            "hit_rate": float(np.mean(abs_ms <= HIT_WINDOW * 1000.0)) if beats.size else 0.0,
            "motion_beats": int(inside.size),
            "density": float(inside.size / beats.size) if beats.size else 0.0,
            "precision": precision(inside, reference),
            "precision_chance": float(np.mean([precision(inside + shift, reference) for shift in shifts]))}


def precision(motion_beats: np.ndarray, reference: np.ndarray) -> float:
    """The share of ``motion_beats`` within HIT_WINDOW of a ``reference`` beat (0.0 when there are none)."""
    if motion_beats.size == 0 or reference.size == 0:
        return 0.0
    return float(np.mean(np.abs(_nearest(motion_beats, reference) - motion_beats) <= HIT_WINDOW))

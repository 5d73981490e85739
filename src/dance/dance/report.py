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
"""

from __future__ import annotations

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

"""Measured quality of a performance, on the simulated (or measured) joint positions.

bas, as Bailando and EDGE compute it: motion beats are the local minima of the mean 3-D joint
speed at 60 fps smoothed by a Gaussian of sigma 5 frames; bas is the mean over music beats of
exp(-d^2 / (2 * 3^2)), d the distance in frames to the nearest motion beat.

beat_offset_ms measures sync, not choreography: it is taken at the music beats the plan accents
(the commanded motion has a motion beat within ACCENT_WINDOW of the music beat; a move that
sweeps across two beats accents only one of them), as the distance from the music beat to the
nearest measured motion beat. The fraction of accented beats is reported beside it. The lag is
the median of measured minus commanded motion beat over the accented beats: what `dance
calibrate` compensates.
"""

from __future__ import annotations

import numpy as np
import scipy.ndimage
import scipy.signal

from motion_library.kinematics import Kinematics

BAS_FPS = 60.0
BAS_SMOOTHING = 5.0
BAS_SIGMA = 3.0


def motion_beats(times: np.ndarray, positions: np.ndarray, kinematics: Kinematics) -> np.ndarray:
    """Motion beat times (s) of joint trajectories sampled at ``times``."""
    grid = np.arange(times[0], times[-1], 1.0 / BAS_FPS)
    resampled = np.column_stack([np.interp(grid, times, positions[:, j]) for j in range(positions.shape[1])])
    points = kinematics.points(resampled)
    speed = np.linalg.norm(np.diff(points, axis=0), axis=-1).mean(axis=1) * BAS_FPS
    smooth = scipy.ndimage.gaussian_filter1d(speed, BAS_SMOOTHING)
    minima = scipy.signal.argrelextrema(smooth, np.less)[0]
    minima = minima[(minima > 0) & (minima < smooth.size - 1)]
    # a parabola through each minimum and its neighbours: beat times finer than a frame, so that
    # a lag of a few milliseconds can be measured
    left, centre, right = smooth[minima - 1], smooth[minima], smooth[minima + 1]
    curvature = left - 2.0 * centre + right
    shift = np.where(curvature > 0, 0.5 * (left - right) / np.where(curvature > 0, curvature, 1.0), 0.0)
    # speed[i] is between frames i and i + 1
    return grid[minima] + (0.5 + np.clip(shift, -0.5, 0.5)) / BAS_FPS


def beat_alignment(music_beats: np.ndarray, beats_of_motion: np.ndarray) -> tuple[float, np.ndarray]:
    """(bas, offsets in s) of music beats against motion beats."""
    if beats_of_motion.size == 0 or music_beats.size == 0:
        return 0.0, np.full(music_beats.size, np.inf)
    offsets = beats_of_motion[np.abs(music_beats[:, None] - beats_of_motion[None, :]).argmin(axis=1)] - music_beats
    frames = offsets * BAS_FPS
    return float(np.mean(np.exp(-(frames**2) / (2 * BAS_SIGMA**2)))), offsets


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

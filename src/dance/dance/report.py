"""Measured quality of a performance, on the simulated (or measured) joint positions.

bas, as Bailando and EDGE compute it: motion beats are the local minima of the mean 3-D joint
speed at 60 fps smoothed by a Gaussian of sigma 5 frames; bas is the mean over music beats of
exp(-d^2 / (2 * 3^2)), d the distance in frames to the nearest motion beat. beat_offset_ms is
the distance from each music beat to its nearest motion beat, in ms.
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
    return grid[minima]


def beat_alignment(music_beats: np.ndarray, beats_of_motion: np.ndarray) -> tuple[float, np.ndarray]:
    """(bas, offsets in s) of music beats against motion beats."""
    if beats_of_motion.size == 0 or music_beats.size == 0:
        return 0.0, np.full(music_beats.size, np.inf)
    offsets = beats_of_motion[np.abs(music_beats[:, None] - beats_of_motion[None, :]).argmin(axis=1)] - music_beats
    frames = offsets * BAS_FPS
    return float(np.mean(np.exp(-(frames**2) / (2 * BAS_SIGMA**2)))), offsets

"""The paper's three motion features and kinematic beats.

Sampling is fixed in beat time: FRAMES_PER_BEAT frames a beat, whatever the clip's tempo, so the
features of clips of different native tempi compare and do not change under the planner's time
warp. Units: metres. With x_i(j) the position of point i (kinematics.py) at frame j:
  intensity I = sum_i sum_j |x_i(j+1) - x_i(j)|   (total path length of all points)
  span      S = sum_i sum_j |x_i(j) - c_i|, c_i the mean of x_i over the clip
  density   D = I / S
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.ndimage
import scipy.signal

FRAMES_PER_BEAT = 8


@dataclass(frozen=True)
class MotionFeatures:
    intensity: float
    span: float
    density: float


def motion_features(points: np.ndarray) -> MotionFeatures:
    """Features of a point trajectory of shape (frames, n_points, 3)."""
    steps = np.linalg.norm(np.diff(points, axis=0), axis=-1)
    intensity = float(steps.sum())
    centroid = points.mean(axis=0, keepdims=True)
    span = float(np.linalg.norm(points - centroid, axis=-1).sum())
    return MotionFeatures(intensity=intensity, span=span, density=intensity / span if span > 1e-12 else 0.0)


def mean_point_speed(points: np.ndarray, rate_hz: float) -> np.ndarray:
    """Mean speed over points, per frame (m/s), same length as ``points``."""
    speed = np.linalg.norm(np.gradient(points, 1.0 / rate_hz, axis=0), axis=-1)
    return speed.mean(axis=1)


def kinematic_beats(points: np.ndarray, rate_hz: float, smoothing_frames: float = 5.0, min_drop: float = 0.1) -> np.ndarray:
    """Frame indices of motion beats: local minima of the smoothed mean point speed.

    A minimum counts when the speed rises on both sides by at least ``min_drop`` of the clip's
    speed range (scipy's prominence), so jitter in a hold is not a beat. A hold (a plateau of
    minimum speed) is a beat where the motion arrives: its first frame, not its middle.
    """
    speed = mean_point_speed(points, rate_hz)
    if smoothing_frames > 0:
        speed = scipy.ndimage.gaussian_filter1d(speed, smoothing_frames, mode="nearest")
    span = speed.max() - speed.min()
    if span <= 1e-9:
        return np.zeros(0, dtype=int)
    speed = np.round(speed / span, 6)  # equal speeds in a hold make one plateau
    _, properties = scipy.signal.find_peaks(-speed, prominence=min_drop, plateau_size=1)
    return np.asarray(properties["left_edges"], dtype=int)


def beat_agreement(motion_beats: np.ndarray, declared: np.ndarray, tolerance: float) -> float:
    """Fraction of motion beats within ``tolerance`` of a declared beat (same units)."""
    if motion_beats.size == 0:
        return 0.0
    distance = np.abs(motion_beats[:, None] - declared[None, :]).min(axis=1)
    return float(np.mean(distance <= tolerance))

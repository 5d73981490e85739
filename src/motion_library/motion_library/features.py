"""The paper's three motion features, and motion beats (kinematic beats, and the speed minima the
Beat Alignment Score takes).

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

from motion_library.kinematics import Kinematics

FRAMES_PER_BEAT = 8
# motion beats as Bailando and EDGE define them for the Beat Alignment Score: minima of the mean
# 3-D point speed at 60 fps smoothed by a Gaussian of sigma 5 frames
BAS_FPS = 60.0
BAS_SMOOTHING = 5.0
BAS_SIGMA = 3.0  # frames: the tolerance of the score's Gaussian
PROFILE_FRAMES_PER_BEAT = 24  # of a clip's speed profile, in beat time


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


def step_speed(points: np.ndarray, rate_hz: float) -> np.ndarray:
    """Mean speed over points between consecutive frames (one value fewer than frames)."""
    return np.linalg.norm(np.diff(points, axis=0), axis=-1).mean(axis=1) * rate_hz


def speed_minima(points: np.ndarray, rate_hz: float = BAS_FPS, smoothing_frames: float = BAS_SMOOTHING,
                 min_prominence: float = 0.0) -> np.ndarray:
    """Motion beats as the Beat Alignment Score takes them: every local minimum of the smoothed mean
    point speed, in frames (fractional: a parabola through each minimum and its neighbours, so that
    a lag of a few milliseconds can be measured). Frame f is the time of ``points[f]``. With
    ``min_prominence`` (a fraction of the speed's range) only minima the speed rises from by that
    much on both sides count."""
    return minima_of_speed(step_speed(points, rate_hz), smoothing_frames, min_prominence)


def minima_of_speed(speed: np.ndarray, smoothing_frames: float, min_prominence: float = 0.0) -> np.ndarray:
    """speed_minima of a speed series, ``speed[i]`` the speed between frames i and i + 1."""
    smooth = scipy.ndimage.gaussian_filter1d(speed, smoothing_frames)
    # find_peaks, not argrelextrema's strict test: a minimum exactly between two frames (a motion
    # symmetric about a beat) is two equal speeds, and it is a motion beat
    minima = scipy.signal.find_peaks(-smooth)[0]
    minima = minima[(minima > 0) & (minima < smooth.size - 1)]
    if min_prominence > 0 and minima.size:
        span = float(smooth.max() - smooth.min())
        prominence = scipy.signal.peak_prominences(-smooth, minima)[0]
        minima = minima[prominence >= min_prominence * span]
    left, centre, right = smooth[minima - 1], smooth[minima], smooth[minima + 1]
    curvature = left - 2.0 * centre + right
    shift = np.where(curvature > 0, 0.5 * (left - right) / np.where(curvature > 0, curvature, 1.0), 0.0)
    return minima + 0.5 + np.clip(shift, -0.5, 0.5)


def motion_beat_times(times: np.ndarray, positions: np.ndarray, kinematics: Kinematics,
                      min_prominence: float = 0.0) -> np.ndarray:
    """Motion beats (s) of joint trajectories sampled at ``times``: speed_minima at BAS_FPS."""
    grid = np.arange(times[0], times[-1], 1.0 / BAS_FPS)
    resampled = np.column_stack([np.interp(grid, times, positions[:, j]) for j in range(positions.shape[1])])
    return times[0] + speed_minima(kinematics.points(resampled), BAS_FPS, BAS_SMOOTHING, min_prominence) / BAS_FPS


def beat_alignment_score(offsets: np.ndarray) -> float:
    """Mean of exp(-d^2 / (2 BAS_SIGMA^2)) over offsets (s) from music beats to their nearest motion beats, d in BAS_FPS frames."""
    frames = np.asarray(offsets) * BAS_FPS
    return float(np.mean(np.exp(-(frames**2) / (2 * BAS_SIGMA**2)))) if frames.size else 0.0


def speed_profile(points: np.ndarray) -> np.ndarray:
    """Mean point speed (m per beat) between frames of points sampled PROFILE_FRAMES_PER_BEAT a beat."""
    return step_speed(points, PROFILE_FRAMES_PER_BEAT)


def predicted_alignment(profile: np.ndarray, seconds_per_beat: float, beats_per_music_beat: float = 1.0) -> float:
    """The Beat Alignment Score a clip would get alone, from its speed profile (in beat time, so
    no kinematics at planning time), played at ``seconds_per_beat`` with a music beat every
    ``beats_per_music_beat`` clip beats (the planner's level), over its inner music beats. The
    tempo matters: at 136 BPM a bounce on every half beat blurs, under the score's 83 ms
    smoothing, into one speed minimum between the beats."""
    sigma = BAS_SMOOTHING / BAS_FPS / seconds_per_beat * PROFILE_FRAMES_PER_BEAT
    minima = minima_of_speed(profile, sigma) / PROFILE_FRAMES_PER_BEAT
    length = profile.size / PROFILE_FRAMES_PER_BEAT
    music = np.arange(beats_per_music_beat, length - 0.5 * beats_per_music_beat, beats_per_music_beat)
    if music.size == 0:
        return 1.0
    if minima.size == 0:
        return 0.0
    return beat_alignment_score(np.abs(music[:, None] - minima[None, :]).min(axis=1) * seconds_per_beat)


def beat_agreement(motion_beats: np.ndarray, declared: np.ndarray, tolerance: float) -> float:
    """Fraction of motion beats within ``tolerance`` of a declared beat (same units)."""
    if motion_beats.size == 0:
        return 0.0
    distance = np.abs(motion_beats[:, None] - declared[None, :]).min(axis=1)
    return float(np.mean(distance <= tolerance))

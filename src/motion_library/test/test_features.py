from __future__ import annotations

import numpy as np
import pytest

from motion_library.features import beat_agreement, kinematic_beats, motion_features


def test_straight_line_by_hand() -> None:
    # one point moving 0.1 m a frame along x for 11 frames (x = 0 .. 1 m): I = 1, c = 0.5,
    # S = sum |x - 0.5| = 2 * (0.5 + 0.4 + 0.3 + 0.2 + 0.1) = 3.0, D = 1/3
    x = np.linspace(0.0, 1.0, 11)
    points = np.zeros((11, 1, 3))
    points[:, 0, 0] = x
    f = motion_features(points)
    assert f.intensity == pytest.approx(1.0)
    assert f.span == pytest.approx(3.0)
    assert f.density == pytest.approx(1.0 / 3.0)


def test_circle_by_hand() -> None:
    # one point on a circle of radius r sampled at n equal steps: every step is a chord
    # 2 r sin(pi / n); the centroid is the centre, so every frame is r away.
    r, n = 0.2, 64
    angle = np.arange(n + 1) * 2 * np.pi / n
    points = np.stack([r * np.cos(angle), r * np.sin(angle), np.zeros_like(angle)], axis=-1)[:, None, :]
    f = motion_features(points)
    assert f.intensity == pytest.approx(n * 2 * r * np.sin(np.pi / n))
    centroid = points[:, 0].mean(axis=0)
    assert f.span == pytest.approx(np.linalg.norm(points[:, 0] - centroid, axis=-1).sum())
    assert f.span == pytest.approx((n + 1) * r, rel=0.02)


def test_features_sum_over_points() -> None:
    line = np.zeros((11, 1, 3))
    line[:, 0, 0] = np.linspace(0, 1, 11)
    two = np.concatenate([line, 2 * line], axis=1)
    f = motion_features(two)
    assert f.intensity == pytest.approx(3.0) and f.span == pytest.approx(9.0)


def test_kinematic_beats_are_speed_minima_and_holds_start_on_arrival() -> None:
    t = np.arange(0, 8, 1 / 8)  # 8 frames a beat
    bounce = np.zeros((t.size, 1, 3))
    bounce[:, 0, 2] = np.cos(np.pi * t)  # extremes (speed 0) on every beat
    beats = kinematic_beats(bounce, rate_hz=8, smoothing_frames=0) / 8
    assert np.allclose(beats, np.arange(1, 8), atol=1 / 8)
    assert beat_agreement(beats, np.arange(9.0), tolerance=1 / 8) == 1.0
    hold = np.zeros((33, 1, 3))
    hold[:9, 0, 0] = np.linspace(0, 1, 9)
    hold[9:17, 0, 0] = 1.0
    hold[17:25, 0, 0] = np.linspace(1, 0, 9)[1:]
    assert kinematic_beats(hold, rate_hz=8, smoothing_frames=0).tolist()[0] in (8, 9)


def test_predicted_alignment_of_stops_on_and_between_the_beats_and_of_a_fast_half_beat_bounce() -> None:
    from motion_library.features import PROFILE_FRAMES_PER_BEAT, predicted_alignment

    beat = np.arange(16 * PROFILE_FRAMES_PER_BEAT) / PROFILE_FRAMES_PER_BEAT
    assert predicted_alignment(np.abs(np.sin(np.pi * beat)), 0.5) > 0.95
    assert predicted_alignment(np.abs(np.cos(np.pi * beat)), 0.5) < 0.01
    # a bounce on every half beat, big around the beat and small between: clear at 60 BPM; at
    # 136 BPM the smoothing keeps only the quiet stretch between the beats
    bounce = np.abs(np.sin(2 * np.pi * beat)) * (1.4 + np.cos(2 * np.pi * beat))
    assert predicted_alignment(bounce, 60 / 60) > 0.9
    assert predicted_alignment(bounce, 60 / 136) < predicted_alignment(bounce, 60 / 60) - 0.3
    assert predicted_alignment(np.abs(np.sin(np.pi * beat)), 0.5, beats_per_music_beat=2.0) > 0.95, "half time: every other beat"


def test_a_turn_on_a_frame_is_a_motion_beat() -> None:
    """A point that turns exactly on a frame moves as far in the step before as in the step after:
    the two equal speeds are one minimum, on that frame (so a clip symmetric about its beats
    predicts, and scores, its beats)."""
    from motion_library.features import PROFILE_FRAMES_PER_BEAT, predicted_alignment, speed_minima, speed_profile

    frames = np.arange(8 * 60 + 1)
    points = np.zeros((frames.size, 1, 3))
    points[:, 0, 0] = np.cos(np.pi * frames / 60)  # turns every 60 frames
    assert np.allclose(speed_minima(points, rate_hz=60.0), np.arange(60, 8 * 60, 60), atol=1e-6)
    beat = np.arange(16 * PROFILE_FRAMES_PER_BEAT + 1) / PROFILE_FRAMES_PER_BEAT
    fine = np.zeros((beat.size, 1, 3))
    fine[:, 0, 0] = np.cos(np.pi * beat)
    assert predicted_alignment(speed_profile(fine), 0.5) > 0.95

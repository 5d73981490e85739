"""The beat-synchronous features the bar network reads."""

from __future__ import annotations

import numpy as np

from music_analyzer.bar_features import N_BAR_FEATURES, SUBDIVISIONS, bar_features, rhythm_pattern
from music_analyzer.beat_features import N_FEATURES, N_MELS


def test_the_rhythm_pattern_shows_where_in_each_beat_notes_start() -> None:
    """A beat of 24 frames holding one long note, then a beat of four notes a sixth apart: the
    first beat's pattern peaks in its first twelfth only, the second's in twelfths 0, 2, 4, 6 and 8."""
    rise = np.zeros(48)
    rise[0] = 1.0
    rise[24 + np.array([0, 4, 8, 12, 16])] = 1.0
    pattern = rhythm_pattern(rise, np.array([0, 24]), np.array([24, 48]))
    assert pattern.shape == (SUBDIVISIONS, 2)
    assert np.flatnonzero(pattern[:, 0]).tolist() == [0]
    assert np.flatnonzero(pattern[:, 1]).tolist() == [0, 2, 4, 6, 8]
    assert np.allclose(pattern[pattern > 0], 1.0 / rise.mean())


def test_bar_features_hold_a_column_a_beat_for_beats_of_any_length() -> None:
    rng = np.random.default_rng(0)
    values = rng.random((N_FEATURES, 400)).astype(np.float32)
    values[N_MELS: 2 * N_MELS] = 0.0
    values[N_MELS: 2 * N_MELS, 300] = 1.0  # one onset, in the beat from 290 to 320
    beat_frames = np.array([10.0, 40.4, 71.0, 100.0, 290.0, 320.0, 399.0])
    features = bar_features(values, rng.random(400), rng.random(400), beat_frames)
    assert features.shape == (N_BAR_FEATURES, beat_frames.size)
    assert np.isfinite(features).all()
    pattern = features[-SUBDIVISIONS:]
    assert np.flatnonzero(pattern.max(axis=0)).tolist() == [4]
    assert int(np.argmax(pattern[:, 4])) == 4  # frame 300 is 10/30 of the beat: its fifth twelfth
    without = bar_features(values, rng.random(400), rng.random(400), beat_frames, rhythm=False)
    assert without.shape == (N_BAR_FEATURES - SUBDIVISIONS, beat_frames.size)
    assert np.array_equal(without[:24], features[:24]), "chroma rows do not depend on the pattern"


def test_a_bar_network_s_row_count_tells_whether_it_reads_the_rhythm_pattern() -> None:
    import pytest

    from music_analyzer.bar_features import reads_rhythm

    assert reads_rhythm(N_BAR_FEATURES) and not reads_rhythm(N_BAR_FEATURES - SUBDIVISIONS)
    with pytest.raises(ValueError, match=f"reads {N_BAR_FEATURES} or {N_BAR_FEATURES - SUBDIVISIONS} rows, not 70"):
        reads_rhythm(70)

"""The beat-synchronous features the bar network reads."""

from __future__ import annotations

import numpy as np

from music_analyzer.bar_features import (
    CHORD_ROWS,
    KEY_ROWS,
    N_BAR_FEATURES,
    SUBDIVISIONS,
    TONAL,
    BarLayout,
    bar_features,
    bar_layout,
    rhythm_pattern,
)
from music_analyzer.beat_features import N_FEATURES, N_MELS, SEMITONE_LOW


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
    without = bar_features(values, rng.random(400), rng.random(400), beat_frames, BarLayout(rhythm=False))
    assert without.shape == (N_BAR_FEATURES - SUBDIVISIONS, beat_frames.size)
    assert np.array_equal(without[:24], features[:24]), "chroma rows do not depend on the pattern"
    tonal = bar_features(values, rng.random(400), rng.random(400), beat_frames, TONAL)
    extra = KEY_ROWS + CHORD_ROWS
    assert tonal.shape == (N_BAR_FEATURES + extra, beat_frames.size)
    assert np.array_equal(tonal[:24], features[:24]) and np.array_equal(tonal[-extra - SUBDIVISIONS:-extra], pattern)
    chords = bar_features(values, rng.random(400), rng.random(400), beat_frames, BarLayout(chords=True))
    np.testing.assert_array_equal(chords[-CHORD_ROWS:], tonal[-CHORD_ROWS:])


def test_a_bar_network_s_row_count_tells_which_rows_it_reads() -> None:
    import pytest

    assert bar_layout(N_BAR_FEATURES) == BarLayout(rhythm=True)
    assert bar_layout(N_BAR_FEATURES - SUBDIVISIONS) == BarLayout(rhythm=False)
    assert bar_layout(N_BAR_FEATURES + KEY_ROWS + CHORD_ROWS) == TONAL == BarLayout(key=True, chords=True)
    assert bar_layout(N_BAR_FEATURES + CHORD_ROWS) == BarLayout(chords=True)
    with pytest.raises(ValueError, match=f"reads {N_BAR_FEATURES}, {N_BAR_FEATURES - SUBDIVISIONS}, "
                                         f"{N_BAR_FEATURES + KEY_ROWS + CHORD_ROWS}, {N_BAR_FEATURES + CHORD_ROWS} rows, not 71"):
        bar_layout(71)


def _chords(roots: list[int], shift: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Features of one major triad a beat (24 frames each) on the given roots (MIDI notes), moved
    by ``shift`` semitones, and the beats' frames."""
    values = np.zeros((N_FEATURES, 24 * len(roots)), dtype=np.float32)
    for k, root in enumerate(roots):
        for note in (root, root + 4, root + 7, root - 12):
            values[2 * N_MELS + note + shift - SEMITONE_LOW, 24 * k: 24 * (k + 1)] = 1.0
    return values, 24.0 * np.arange(len(roots))


def test_the_key_and_chord_rows_mark_where_a_chord_starts_in_any_key() -> None:
    """Two beats of G, two of C, two of F, two of C, and so on: the window of two beats from a
    chord's first beat holds one chord, the one from its second beat two, so its concentration is
    higher on every second beat; the tonic chord agrees with the song most. A key change (the bar
    network's training moves every pitch class alike) leaves the rows as they were."""
    roots = [67, 67, 60, 60, 65, 65, 60, 60] * 4  # the song starts off its tonic
    values, frames = _chords(roots)
    probabilities = np.full(values.shape[1], 0.5)
    tonal = bar_features(values, probabilities, probabilities, frames, TONAL)[-KEY_ROWS - CHORD_ROWS:]
    assert np.isfinite(tonal).all()
    two = tonal[2]
    assert (two[0:-2:2] > two[1:-2:2] + 1.0).all(), "the window from a chord's first beat holds one chord"
    key = tonal[0]
    assert key[np.array(roots) == 60].min() > key[np.array(roots) != 60].max(), "the tonic agrees with the song most"
    moved, _ = _chords(roots, shift=3)
    np.testing.assert_allclose(bar_features(moved, probabilities, probabilities, frames, TONAL)[-KEY_ROWS - CHORD_ROWS:], tonal, atol=1e-5)

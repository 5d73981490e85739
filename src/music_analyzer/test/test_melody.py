"""The melody's notes and the bar phase they imply: transcription of synthesised tones, the note
features, the shipped model on development validation tunes' scores (files it never learnt)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from music_analyzer.beat_features import SR, beat_features
from music_analyzer.melody import (
    BAR_LINE,
    BEAT,
    BETWEEN,
    CLARITY_MIN,
    MODEL,
    MelodyModel,
    bar_shift,
    grid_classes,
    load_model,
    note_features,
    salience,
    salience_rows,
    transcribe,
)


def tone(pitch: int, seconds: float, sr: int = SR) -> np.ndarray:
    """A plucked harmonic tone: six harmonics falling off, a fast attack and an exponential decay."""
    t = np.arange(int(seconds * sr)) / sr
    f0 = 440.0 * 2 ** ((pitch - 69) / 12)
    y = sum(0.7 ** (h - 1) * np.sin(2 * np.pi * f0 * h * t) for h in range(1, 7))
    return (y * np.minimum(1.0, t / 0.005) * np.exp(-t / 0.25)).astype(np.float32)


def melody(pitches: list[int], step: float) -> tuple[np.ndarray, np.ndarray]:
    y = np.zeros(int((len(pitches) + 2) * step * SR), dtype=np.float32)
    onsets = 0.5 + step * np.arange(len(pitches))
    for t, p in zip(onsets, pitches):
        start = int(t * SR)
        note = tone(p, step * 0.95)
        y[start:start + note.size] += note[: y.size - start]
    return y, onsets


TUNE = [62, 66, 69, 66, 74, 69, 66, 69, 71, 67, 71, 74, 76, 74, 71, 67, 69, 73, 76, 73, 69, 67, 64, 62] * 2


def test_the_notes_of_a_melody_alone_are_found_with_their_pitches() -> None:
    y, onsets = melody(TUNE, 0.2)
    notes = transcribe(y, beat_features(y, SR).values)
    assert notes.onsets.size == len(TUNE), notes.onsets
    assert np.max(np.abs(notes.onsets - onsets)) <= 0.03, np.round(notes.onsets - onsets, 3)
    assert np.mean(notes.pitches % 12 == np.array(TUNE) % 12) >= 0.95, (notes.pitches, TUNE)
    assert notes.melody_alone, notes


def test_the_salience_read_with_the_beat_features_is_the_melodys_own() -> None:
    y, _ = melody(TUNE, 0.2)
    plain, shared = beat_features(y, SR), beat_features(y, SR, salience_rows=salience_rows)
    assert np.array_equal(plain.values, shared.values) and np.array_equal(plain.level_db, shared.level_db)
    assert shared.salience is not None and np.array_equal(shared.salience, salience(y))
    once, twice = transcribe(y, shared.values, shared.salience), transcribe(y, plain.values)
    assert np.array_equal(once.onsets, twice.onsets) and np.array_equal(once.pitches, twice.pitches)
    assert (once.clarity, once.bass_share) == (twice.clarity, twice.bass_share)


def test_a_melody_over_a_bass_line_is_not_a_melody_alone() -> None:
    y, _ = melody(TUNE, 0.2)
    bass, _ = melody([38, 38, 45, 45, 43, 43, 45, 45] * 6, 0.4)
    n = min(y.size, bass.size)
    notes = transcribe(y[:n] + 1.5 * bass[:n], beat_features(y[:n] + 1.5 * bass[:n], SR).values)
    assert not notes.melody_alone, notes
    assert bar_shift(notes, np.arange(0.5, 10.0, 0.4), np.arange(24) % 2, 2) == 0


def test_each_note_is_described_by_its_neighbours_and_the_tunes_median() -> None:
    onsets = np.array([0.0, 0.5, 1.0, 2.0, 2.25, 2.5])  # beats
    features = note_features(onsets, np.array([60, 62, 72, 71, 59, 60]))
    assert features.shape == (6, 13 + 13 + 12 * 13 + 1)
    rhythm, inside = features[:, :13], features[:, 13:26]
    median = features[0, -1]
    assert median == pytest.approx(np.log2(0.5))
    assert rhythm[2, 6] == pytest.approx(np.log2(1.0) - median)  # the note itself: a whole beat to the next
    assert inside[0].tolist() == [0] * 6 + [1] * 6 + [0]  # nothing before the first note; five after it
    steps = features[:, 26:-1].reshape(6, 12, 13)  # (note, pitch-class step + 6, neighbour + 6)
    assert steps[2, :, 6].tolist() == [0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0]  # 62 -> 72: a pitch-class step of -2
    assert steps[4, :, 6].tolist() == [0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0]  # 71 -> 59, an octave: 0


def test_the_shipped_model_loads_and_gives_probabilities() -> None:
    model = load_model()
    onsets = np.arange(32) * 0.25
    ratio = model.log_likelihood_ratio(note_features(onsets, np.array(TUNE[:32])))
    probabilities = np.exp(ratio) * model.prior[None, :]
    assert np.allclose(probabilities.sum(axis=1), 1.0, atol=1e-5)
    assert str(np.load(MODEL)["recipe"]).startswith("scripts/train_melody_model.py")


def test_a_saved_model_loads_as_it_was(tmp_path: Path) -> None:
    model = load_model()
    model.save(tmp_path / "m.npz", recipe="test")
    again = MelodyModel.load(tmp_path / "m.npz")
    features = note_features(np.arange(20) * 0.5, np.arange(60, 80))
    assert np.array_equal(model.log_likelihood_ratio(features), again.log_likelihood_ratio(features))


def test_grid_classes_name_bar_lines_beats_and_the_notes_between() -> None:
    beats = np.arange(8) * 0.5
    classes = grid_classes(np.array([0.0, 0.25, 0.5, 1.02, 1.12]), beats, np.arange(8) % 2)
    assert classes.tolist() == [BAR_LINE, BETWEEN, BEAT, BAR_LINE, BETWEEN]


# development validation tunes (their files were left out of the model's training) whose renderings
# the bar network hears a beat late
@pytest.mark.parametrize("stem", ["HalfPennyReel", "GladiatorReel", "InimitableReel"])
def test_a_reels_notes_put_back_the_bar_lines_heard_a_beat_late(stem: str, played: Callable) -> None:
    notes, beats, positions = played(stem)
    assert bar_shift(notes, beats, positions, 2) == 0
    assert bar_shift(notes, beats, (positions + 1) % 2, 2) == 1


def test_the_bar_lines_of_a_band_stay_as_decoded(played: Callable) -> None:
    notes, beats, positions = played("HalfPennyReel")
    band = replace(notes, clarity=CLARITY_MIN - 0.1)
    assert bar_shift(band, beats, (positions + 1) % 2, 2) == 0
    assert bar_shift(replace(notes, bass_share=0.5), beats, (positions + 1) % 2, 2) == 0


def test_silence_and_a_short_sound_have_no_melody() -> None:
    for y in (np.zeros(5 * SR, dtype=np.float32), tone(69, 0.5)):
        notes = transcribe(y, beat_features(y, SR).values)
        assert notes.onsets.size <= 1 and not notes.melody_alone, notes

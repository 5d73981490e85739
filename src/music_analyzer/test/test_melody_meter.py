"""The meter a melody alone implies: its rhythm features, and the shipped model on development
validation tunes' scores (files it never learnt from) and on synthetic notes."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from music_analyzer.melody import CLARITY_MIN, Notes
from music_analyzer.melody_meter import (
    LAGS,
    MIN_BEATS,
    MODEL,
    N_FEATURES,
    MeterModel,
    load_model,
    melody_meter,
    rhythm_features,
)

BEAT = 0.5  # s


def _notes(onsets_in_beats: np.ndarray, pitches: np.ndarray) -> tuple[Notes, np.ndarray]:
    onsets = onsets_in_beats * BEAT
    notes = Notes(onsets=onsets, pitches=pitches, clarity=2 * CLARITY_MIN, bass_share=0.0)
    return notes, np.arange(0.0, onsets[-1] + BEAT, BEAT)


def test_a_dotted_rhythm_even_halves_and_triplets_fill_their_own_fractions_of_a_beat() -> None:
    beats = np.arange(64) * BEAT
    pitches = np.full(128, 60)
    dotted = (np.arange(64)[:, None] + np.array([0.0, 0.75])[None, :]).ravel() * BEAT
    halves = np.arange(128) * 0.5 * BEAT
    triplets = np.arange(192) / 3 * BEAT
    whole, quarter, third, half, density = rhythm_features(dotted, pitches, beats)[:5]
    assert quarter > 0.95 and max(whole, third, half) < 0.05 and density == pytest.approx(1.0)
    assert rhythm_features(halves, pitches, beats)[3] > 0.95
    assert rhythm_features(triplets, np.full(192, 60), beats)[2] > 0.95
    assert rhythm_features(dotted, pitches, beats).shape == (N_FEATURES,)


def test_a_tune_repeating_every_three_beats_is_alike_at_three_and_not_at_two() -> None:
    onsets = np.arange(96, dtype=float)
    pitches = np.tile([60, 64, 67], 32)
    notes, beats = _notes(onsets, pitches)
    alike = dict(zip(LAGS, rhythm_features(notes.onsets, notes.pitches, beats)[5:]))
    assert alike[3] > alike[2] and alike[12] > alike[8] and alike[6] > alike[4]


# development validation tunes from their scores, played at 110 beats a minute: their files were
# left out of the model's training
@pytest.mark.parametrize(("stem", "meter"), [("NealGowsWifeStrathspey", 4), ("LadyLoudensStrathspey", 4),
                                             ("WalkAroundDontGetWeary", 4), ("LeatherTheWigJig", 3),
                                             ("WhiskeyAndBeer", 3), ("HalfPennyReel", 2),
                                             ("ExilesLamentJig", 2), ("PomonaHornpipe", 2)])
def test_a_melody_heard_in_two_gets_the_meter_of_its_score(stem: str, meter: int, played: Callable) -> None:
    notes, beats, _ = played(stem)
    assert melody_meter(notes, beats, 2) == meter


def test_the_meter_stays_as_decoded_unless_a_melody_alone_is_heard_in_two(played: Callable) -> None:
    notes, beats, _ = played("NealGowsWifeStrathspey")
    assert melody_meter(notes, beats, 2) == 4
    assert melody_meter(notes, beats, 3) == 3  # decoded in three: not asked
    assert melody_meter(replace(notes, clarity=CLARITY_MIN - 0.1), beats, 2) == 2  # a band
    assert melody_meter(replace(notes, bass_share=0.5), beats, 2) == 2
    assert melody_meter(notes, beats[:MIN_BEATS - 1], 2) == 2  # too short to hear phrases


def test_the_shipped_model_loads_as_saved_and_gives_probabilities(tmp_path: Path, played: Callable) -> None:
    model = load_model()
    assert str(np.load(MODEL)["recipe"]).startswith("scripts/train_meter_model.py")
    assert model.meters.tolist() == [2, 3, 4] and model.coef.shape == (3, N_FEATURES)
    notes, beats, _ = played("HalfPennyReel")
    features = rhythm_features(notes.onsets, notes.pitches, beats)
    p = model.probabilities(features)
    assert p.sum() == pytest.approx(1.0) and np.all(p >= 0)
    model.save(tmp_path / "m.npz", recipe="test")
    assert np.array_equal(MeterModel.load(tmp_path / "m.npz").probabilities(features), p)


def test_the_training_script_names_a_corpus_that_is_not_there(tmp_path: Path) -> None:
    script = Path(__file__).resolve().parents[3] / "scripts" / "train_meter_model.py"
    run = subprocess.run([sys.executable, str(script), "--corpus", str(tmp_path / "none"), "--out", str(tmp_path / "m.npz")],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and "--corpus" in run.stderr and "manifest.json" in run.stderr, run.stderr
    assert "Traceback" not in run.stderr and not (tmp_path / "m.npz").exists()

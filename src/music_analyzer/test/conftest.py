from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf

SONGS = Path(__file__).resolve().parents[2] / "dance" / "dance" / "songs"


@pytest.fixture(scope="session")
def default_song() -> Path:
    return SONGS / "default.ogg"


@pytest.fixture(scope="session")
def default_truth() -> dict:
    return json.loads((SONGS / "default.json").read_text())


@pytest.fixture(scope="session")
def default_analysis(default_song: Path):  # type: ignore[no-untyped-def]
    from music_analyzer.analysis import analyze

    return analyze(default_song)


@pytest.fixture(scope="session")
def song_audio(default_song: Path) -> tuple[np.ndarray, int]:
    audio, sr = sf.read(default_song, dtype="float32")
    return audio, sr


Played = Callable[..., tuple["Notes", np.ndarray, np.ndarray]]  # noqa: F821 - music_analyzer.melody.Notes


@pytest.fixture(scope="session")
def played() -> Played:
    """``played(stem, bpm=110.0)``: a music21 folk tune's notes from its score as played at ``bpm``
    (a clear melody alone), its true beats and their bar positions."""
    from music_analyzer.corpus import folk
    from music_analyzer.melody import CLARITY_MIN, Notes

    def play(stem: str, bpm: float = 110.0) -> tuple[Notes, np.ndarray, np.ndarray]:
        path = next(p for p in folk.tune_paths() if p.stem == stem)
        tune = folk.read_tunes(path)[0]
        seconds = 60.0 / bpm / tune.beat_length
        onsets = np.array([n[0] for n in tune.notes]) * seconds
        notes = Notes(onsets=onsets, pitches=np.array([n[2] for n in tune.notes]), clarity=2 * CLARITY_MIN, bass_share=0.0)
        first_bar = next(b[0] for b in tune.bars if b[1] >= max(c[1] for c in tune.bars) / 2) * seconds
        beat = tune.beat_length * seconds
        beats = np.arange(first_bar - 4 * beat, onsets[-1] + beat, beat)
        positions = np.round((beats - first_bar) / beat).astype(int) % tune.beats_per_bar
        return notes, beats, positions

    return play

from __future__ import annotations

import json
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

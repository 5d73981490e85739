"""beat_dp is librosa's dynamic-programming beat tracker frame for frame, without librosa.beat's import."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from music_analyzer import beat_dp, beats
from music_analyzer.audio import ANALYSIS_SR, load_audio

HOP = 512


def _librosa(oenv: np.ndarray, bpm: np.ndarray | float) -> np.ndarray:
    import librosa.beat

    _, frames = librosa.beat.beat_track(onset_envelope=oenv, sr=ANALYSIS_SR, hop_length=HOP, bpm=bpm, tightness=200, trim=False)
    return np.asarray(frames)


def test_same_beats_as_librosa_on_the_bundled_song_with_a_tempo_curve(default_song: Path) -> None:
    y = load_audio(default_song, ANALYSIS_SR)
    spectra = beats.beat_spectra(y, ANALYSIS_SR, HOP)
    oenv = beats.onset_envelope(y, ANALYSIS_SR, HOP, spectra)
    tempo, _ = beats._global_tempo(oenv, ANALYSIS_SR, HOP)
    curve = beats._local_tempo(oenv, ANALYSIS_SR, HOP, tempo)
    assert np.ptp(curve) > 0, "the curve varies: the time-varying path is exercised"
    np.testing.assert_array_equal(beat_dp.track(oenv, curve, ANALYSIS_SR / HOP, 200), _librosa(oenv, curve))


@pytest.mark.parametrize("bpm", [70.0, 123.0, 176.0])
def test_same_beats_as_librosa_on_noisy_click_envelopes(bpm: float) -> None:
    rng = np.random.default_rng(int(bpm))
    rate = ANALYSIS_SR / HOP
    oenv = rng.random(1500).astype(np.float32) * 0.3
    period = rate * 60.0 / (bpm * rng.uniform(0.97, 1.03))
    oenv[np.round(np.arange(40, 1500, period)).astype(int)] += 2.0
    oenv[:25] = 0.0  # a silent start: the first-beat rule
    expected = _librosa(oenv, bpm)
    np.testing.assert_array_equal(beat_dp.track(oenv, np.array([bpm]), rate, 200), expected)
    assert expected.size > 10


def test_no_onsets_no_beats_and_bad_tempo_named() -> None:
    assert beat_dp.track(np.zeros(100, dtype=np.float32), np.array([120.0]), 43.0, 200).size == 0
    with pytest.raises(ValueError, match="bpm"):
        beat_dp.track(np.ones(100, dtype=np.float32), np.array([0.0]), 43.0, 200)


def test_analysis_does_not_import_librosa_beat(default_song: Path) -> None:
    code = ("import sys; from music_analyzer.analysis import analyze; analyze(sys.argv[1]); "
            "print('librosa.beat' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code, str(default_song)], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False", "importing librosa.beat compiles numba code in every process"

"""dsp.py gives librosa's values without importing librosa (whose numba kernels share a disk cache)."""

from __future__ import annotations

import numpy as np
import pytest

from music_analyzer import dsp, spectra
from music_analyzer.features import pick_onsets

SR = 22050


@pytest.fixture(scope="module")
def librosa():  # type: ignore[no-untyped-def]
    import librosa

    return librosa


@pytest.fixture(scope="module")
def signal() -> np.ndarray:
    rng = np.random.default_rng(0)
    t = np.arange(SR * 3) / SR
    y = 0.3 * np.sin(2 * np.pi * 220 * t) * (1 + np.sin(2 * np.pi * 2 * t)) + 0.05 * rng.standard_normal(t.size)
    return y.astype(np.float32)


def test_mel_filters(librosa) -> None:  # type: ignore[no-untyped-def]
    for kwargs in ({"n_fft": 512, "n_mels": 40}, {"n_fft": 2048, "n_mels": 64, "fmin": 30.0, "fmax": 8000.0}):
        n_fft = kwargs.pop("n_fft")
        assert np.allclose(dsp.mel_filters(SR, n_fft, **kwargs), librosa.filters.mel(sr=SR, n_fft=n_fft, **kwargs), atol=1e-7)


def test_spectra_and_their_features(librosa, signal: np.ndarray) -> None:  # type: ignore[no-untyped-def]
    power = np.concatenate([p for _, p in spectra.chunks(signal, 512, 512, chunk_frames=50)], axis=1)
    reference = np.abs(librosa.stft(signal, n_fft=512, hop_length=512)) ** 2
    assert power.shape == reference.shape and np.allclose(power, reference, rtol=1e-4, atol=1e-6)
    magnitude = np.sqrt(reference)
    assert np.allclose(dsp.spectral_centroid(magnitude, SR, 512), librosa.feature.spectral_centroid(S=magnitude, sr=SR, n_fft=512))
    assert np.allclose(dsp.spectral_rolloff(magnitude, SR, 512), librosa.feature.spectral_rolloff(S=magnitude, sr=SR, n_fft=512))
    assert np.allclose(dsp.rms_from_magnitude(magnitude, 512), librosa.feature.rms(S=magnitude, frame_length=512), rtol=1e-5)
    mel_db = dsp.power_to_db(dsp.mel_filters(SR, 512, 40) @ reference)
    assert np.allclose(mel_db, librosa.power_to_db(librosa.filters.mel(sr=SR, n_fft=512, n_mels=40) @ reference), atol=1e-3)
    assert np.allclose(dsp.mfcc(mel_db, 6), librosa.feature.mfcc(S=mel_db, n_mfcc=6), atol=1e-3)
    assert np.allclose(dsp.onset_strength(mel_db), librosa.onset.onset_strength(S=mel_db, sr=SR), atol=1e-4)
    assert np.allclose(spectra.frame_rms(signal, 512, 512), librosa.feature.rms(y=signal, frame_length=512, hop_length=512)[0], rtol=1e-4)
    ours, theirs = spectra.frame_zero_crossings(signal, 512, 512), librosa.feature.zero_crossing_rate(signal, frame_length=512, hop_length=512)[0]
    assert ours.shape == theirs.shape and np.allclose(ours[1:-1], theirs[1:-1]), "the end frames: zeros padded, librosa repeats the edge"
    assert np.allclose(dsp.autocorrelate(signal[:4000], 500), librosa.autocorrelate(signal[:4000], max_size=500), rtol=1e-4, atol=1e-3)
    assert np.allclose(dsp.amplitude_to_db(magnitude), librosa.amplitude_to_db(magnitude), atol=1e-3)


def test_onset_peaks(librosa) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(1)
    for _ in range(20):
        envelope = (np.abs(rng.standard_normal(3000)) * (rng.random(3000) < 0.3)).astype(np.float32)
        assert np.array_equal(pick_onsets(envelope, SR, 512), librosa.onset.onset_detect(onset_envelope=envelope, sr=SR, hop_length=512))

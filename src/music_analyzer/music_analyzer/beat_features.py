"""What the beat network hears, 50 frames a second: where sounds start, and what is playing.

The signal is first scaled to a fixed RMS, so a quiet recording gives the network the same
picture as a loud one. Frames every 441 samples at 22 050 Hz (20 ms: 50 fps), centred:
- onsets: a 2048-sample Hann window, 64 mel bands from 30 Hz to 8 kHz, ``log(1 + 10 |X|)``, and
  its rise, the positive difference to the frame two back (the nearest whose window overlaps by
  half, as in SuperFlux);
- harmony: a 4096-sample window, one triangular band a semitone from C2 (65 Hz) to C8, the same
  log magnitude: chord and bass changes mark the bar lines.
The training script and the tracker compute features with this one function.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from music_analyzer.dsp import fft_frequencies, hz_to_midi, mel_filters
from music_analyzer.spectra import framewise

SR = 22050
HOP = 441
FPS = SR / HOP  # 50.0
N_FFT = 2048
N_MELS = 64
FMIN, FMAX = 30.0, 8000.0
RISE_LAG = 2
HARMONY_FFT = 4096
SEMITONE_LOW, SEMITONES = 36, 72  # MIDI notes C2 .. B7
TARGET_RMS = 0.05
N_FEATURES = 2 * N_MELS + SEMITONES


@dataclass(frozen=True)
class BeatFeatures:
    """(N_FEATURES, frames) float32 features and, per frame, the level (dB) of the unscaled signal."""

    values: np.ndarray
    level_db: np.ndarray
    salience: np.ndarray | None = None  # (pitches, frames) melody.salience_rows of the same spectrogram, when asked for

    @property
    def frames(self) -> int:
        return int(self.values.shape[1])


def _gain(y: np.ndarray) -> float:
    """The factor that scales ``y`` to TARGET_RMS (applied to each chunk's spectrum, not to a copy
    of the whole signal)."""
    rms = float(np.sqrt(np.mean(np.square(y, dtype=np.float64)))) if y.size else 0.0
    return TARGET_RMS / rms if rms > 1e-8 else 1.0


def beat_features(y: np.ndarray, sr: int = SR,
                  salience_rows: Callable[[np.ndarray], np.ndarray] | None = None) -> BeatFeatures:
    """Features of mono ``y`` at ``sr`` (must be SR: the network was trained at that rate); with
    ``salience_rows`` (melody.salience_rows), also those rows of the same 2048-point power
    spectrogram of the unscaled signal, so that the melody's pitches cost no second one."""
    if sr != SR:
        raise ValueError(f"beat features need {SR} Hz audio, got {sr} Hz")
    y = np.asarray(y, dtype=np.float32)
    gain = _gain(y)
    if salience_rows is None:
        rows = framewise(y, N_FFT, HOP, lambda power: mel_rows(power, gain))
    else:
        rows = framewise(y, N_FFT, HOP, lambda power: np.vstack([mel_rows(power, gain), salience_rows(power)]))
    harmony = framewise(y, HARMONY_FFT, HOP, lambda power: harmony_rows(power, gain))
    mel = rows[:N_MELS]
    values, level_db = assemble(mel, rows[N_MELS], harmony, np.repeat(mel[:, :1], RISE_LAG, axis=1))
    return BeatFeatures(values=values, level_db=level_db, salience=None if salience_rows is None else rows[N_MELS + 1:])


@functools.cache
def _banks() -> tuple[np.ndarray, np.ndarray]:
    return mel_filters(SR, N_FFT, n_mels=N_MELS, fmin=FMIN, fmax=FMAX), semitone_filters(SR, HARMONY_FFT)


def mel_rows(power: np.ndarray, gain: float) -> np.ndarray:
    """(N_MELS + 1, frames): ``log(1 + 10 |X|)`` in the mel bands of a 2048-point power spectrogram
    of the signal scaled by ``gain``, and the frames' unscaled power sum (for the level)."""
    magnitude = np.sqrt(power)
    return np.vstack([np.log1p(10.0 * gain * (_banks()[0] @ magnitude)), power.sum(axis=0, keepdims=True)])


def harmony_rows(power: np.ndarray, gain: float) -> np.ndarray:
    """(SEMITONES, frames) the same log magnitude in the semitone bands of a 4096-point spectrogram."""
    return np.log1p(10.0 * gain * (_banks()[1] @ np.sqrt(power)))


def assemble(mel: np.ndarray, power_sum: np.ndarray, harmony: np.ndarray, before: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The (N_FEATURES, frames) features and the level (dB) from the rows; ``before`` is the log-mel
    of the RISE_LAG frames before the first (its own first frame repeated at the signal's start)."""
    n = min(mel.shape[1], harmony.shape[1])
    joined = np.concatenate([before, mel[:, :n]], axis=1)
    values = np.empty((N_FEATURES, n), dtype=np.float32)
    values[:N_MELS] = mel[:, :n]
    values[N_MELS:2 * N_MELS] = np.maximum(joined[:, RISE_LAG:] - joined[:, :n], 0.0)
    values[2 * N_MELS:] = harmony[:, :n]
    level_db = (10.0 * np.log10(power_sum[:n] / (N_FFT * 0.375 * N_FFT) + 1e-12)).astype(np.float32)
    return values, level_db


def semitone_filters(sr: int, n_fft: int) -> np.ndarray:
    """(SEMITONES, bins) triangles on the MIDI note scale, one a semitone, each reaching to its
    neighbours' centres; a band narrower than a bin is the bin nearest its centre."""
    notes = hz_to_midi(np.maximum(fft_frequencies(sr, n_fft), 1e-6))
    bank = np.zeros((SEMITONES, notes.size), dtype=np.float32)
    for k in range(SEMITONES):
        centre = SEMITONE_LOW + k
        weights = np.maximum(0.0, 1.0 - np.abs(notes - centre))
        if not weights.any():
            weights[np.argmin(np.abs(notes - centre))] = 1.0
        bank[k] = weights / weights.sum()
    return bank


def frames_to_time(frames: np.ndarray | float) -> np.ndarray:
    return np.asarray(frames, dtype=float) / FPS

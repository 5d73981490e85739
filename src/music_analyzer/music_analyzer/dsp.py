"""The spectral building blocks of the analysis, as librosa 0.11 defines them, in numpy and scipy.

Why not librosa itself: importing librosa's utilities compiles (or loads) a dozen numba
kernels with an on-disk cache, and two processes doing that for the first time at once corrupt
the cache, after which every analysis in that environment crashes. The bringup graph and
``dance experiment`` start several analysing processes. These functions give librosa's values
(tested against it to float precision) without importing it.
"""

from __future__ import annotations

import numpy as np
import scipy.fft
import scipy.signal


def fft_frequencies(sr: float, n_fft: int) -> np.ndarray:
    """Centre frequency (Hz) of each rfft bin."""
    return np.fft.rfftfreq(n_fft, 1.0 / sr)


def hz_to_mel(frequencies: np.ndarray | float) -> np.ndarray:
    """Slaney's mel scale: linear below 1 kHz, logarithmic above."""
    f = np.asanyarray(frequencies, dtype=float)
    f_sp, min_log_hz = 200.0 / 3, 1000.0
    min_log_mel, logstep = min_log_hz / f_sp, np.log(6.4) / 27.0
    mels = f / f_sp
    return np.where(f >= min_log_hz, min_log_mel + np.log(np.maximum(f, 1e-12) / min_log_hz) / logstep, mels)


def mel_to_hz(mels: np.ndarray) -> np.ndarray:
    m = np.asanyarray(mels, dtype=float)
    f_sp, min_log_hz = 200.0 / 3, 1000.0
    min_log_mel, logstep = min_log_hz / f_sp, np.log(6.4) / 27.0
    return np.where(m >= min_log_mel, min_log_hz * np.exp(logstep * (m - min_log_mel)), f_sp * m)


def mel_filters(sr: float, n_fft: int, n_mels: int = 128, fmin: float = 0.0, fmax: float | None = None) -> np.ndarray:
    """(n_mels, 1 + n_fft // 2) triangular filters on Slaney's mel scale, Slaney-normalised
    (``librosa.filters.mel`` with its defaults)."""
    fmax = sr / 2.0 if fmax is None else fmax
    fftfreqs = fft_frequencies(sr, n_fft)
    mel_f = mel_to_hz(np.linspace(hz_to_mel(fmin), hz_to_mel(fmax), n_mels + 2))
    fdiff = np.diff(mel_f)
    ramps = np.subtract.outer(mel_f, fftfreqs)
    lower = -ramps[:-2] / fdiff[:-1, None]
    upper = ramps[2:] / fdiff[1:, None]
    weights = np.maximum(0.0, np.minimum(lower, upper))
    weights *= (2.0 / (mel_f[2: n_mels + 2] - mel_f[:n_mels]))[:, None]
    return weights.astype(np.float32)


def hann(n: int) -> np.ndarray:
    """The periodic Hann window librosa's STFT uses."""
    return scipy.signal.get_window("hann", n, fftbins=True)


def frame(y: np.ndarray, frame_length: int, hop_length: int) -> np.ndarray:
    """(frames, frame_length) view of ``y``, no padding (librosa's ``center=False``)."""
    if y.size < frame_length:
        return np.zeros((0, frame_length), dtype=y.dtype)
    return np.lib.stride_tricks.sliding_window_view(y, frame_length)[::hop_length]


def power_spectrogram(y: np.ndarray, n_fft: int, hop_length: int) -> np.ndarray:
    """(1 + n_fft // 2, frames) float32 |STFT|^2 of ``y`` with a Hann window, ``center=False``."""
    frames = frame(y, n_fft, hop_length)
    spectrum = scipy.fft.rfft(frames * hann(n_fft).astype(np.float32), axis=1)
    return (spectrum.real**2 + spectrum.imag**2).T.astype(np.float32)


def power_to_db(power: np.ndarray, ref: float = 1.0, amin: float = 1e-10, top_db: float | None = 80.0) -> np.ndarray:
    db = 10.0 * np.log10(np.maximum(amin, power)) - 10.0 * np.log10(max(amin, ref))
    return np.maximum(db, db.max() - top_db) if top_db is not None and db.size else db


def amplitude_to_db(amplitude: np.ndarray, ref: float = 1.0, amin: float = 1e-5, top_db: float | None = 80.0) -> np.ndarray:
    return power_to_db(np.square(np.abs(amplitude)), ref=ref**2, amin=amin**2, top_db=top_db)


def spectral_centroid(magnitude: np.ndarray, sr: float, n_fft: int) -> np.ndarray:
    """(1, frames) magnitude-weighted mean frequency, Hz."""
    weights = magnitude / np.maximum(magnitude.sum(axis=0, keepdims=True), np.finfo(magnitude.dtype).tiny)
    return (fft_frequencies(sr, n_fft)[:, None] * weights).sum(axis=0, keepdims=True)


def spectral_rolloff(magnitude: np.ndarray, sr: float, n_fft: int, roll_percent: float = 0.85) -> np.ndarray:
    """(1, frames) the lowest frequency below which ``roll_percent`` of the magnitude lies, Hz."""
    total = np.cumsum(magnitude, axis=0)
    reached = total >= roll_percent * total[-1:, :]
    freq = fft_frequencies(sr, n_fft)
    return freq[np.argmax(reached, axis=0)][None, :]


def rms_from_magnitude(magnitude: np.ndarray, frame_length: int) -> np.ndarray:
    """(1, frames) RMS of each frame from its magnitude spectrum (Parseval, as librosa does)."""
    power = np.square(magnitude, dtype=np.float64)
    power[0] *= 0.5
    if frame_length % 2 == 0:
        power[-1] *= 0.5
    return np.sqrt(2.0 * power.sum(axis=0, keepdims=True) / frame_length**2).astype(np.float32)


def frame_rms(samples: np.ndarray, frame_length: int, hop_length: int) -> np.ndarray:
    """RMS of each frame of ``samples`` (no padding)."""
    frames = frame(samples, frame_length, hop_length)
    return np.sqrt(np.mean(np.square(frames, dtype=np.float64), axis=1)).astype(np.float32)


def zero_crossing_rate(samples: np.ndarray, frame_length: int, hop_length: int, threshold: float = 1e-10) -> np.ndarray:
    """Fraction of each frame's samples where the sign changes from the sample before (zero
    counts as positive; values within ``threshold`` of zero are zero), no padding."""
    frames = frame(samples, frame_length, hop_length)
    signs = np.signbit(np.where(np.abs(frames) <= threshold, 0.0, frames))
    return (np.count_nonzero(signs[:, 1:] != signs[:, :-1], axis=1) / frame_length).astype(np.float64)


def mfcc(mel_db: np.ndarray, n_mfcc: int) -> np.ndarray:
    """The first ``n_mfcc`` cepstral coefficients of a dB mel spectrogram (orthonormal DCT-II)."""
    return scipy.fft.dct(mel_db, axis=0, type=2, norm="ortho")[:n_mfcc]


def onset_strength(mel_db: np.ndarray, n_fft: int = 2048, hop_length: int = 512) -> np.ndarray:
    """librosa's onset strength of a dB spectrogram: the mean over bands of the rise from the
    frame before, shifted to the frames' centres (``center=True``)."""
    if mel_db.shape[1] < 2:
        return np.zeros(mel_db.shape[1])
    rise = np.maximum(0.0, mel_db[:, 1:] - mel_db[:, :-1]).mean(axis=0)
    pad = 1 + n_fft // (2 * hop_length)
    return np.pad(rise, (pad, 0))[: mel_db.shape[1]]


def autocorrelate(y: np.ndarray, max_size: int | None = None) -> np.ndarray:
    """Autocorrelation of ``y`` at lags 0 .. max_size - 1, by FFT."""
    n = y.size
    max_size = n if max_size is None else int(min(max_size, n))
    n_pad = scipy.fft.next_fast_len(2 * n - 1, real=True)
    spectrum = scipy.fft.rfft(y, n=n_pad)
    return scipy.fft.irfft(spectrum.real**2 + spectrum.imag**2, n=n_pad)[:max_size]


def hz_to_midi(frequencies: np.ndarray) -> np.ndarray:
    return 12.0 * (np.log2(np.asanyarray(frequencies, dtype=float)) - np.log2(440.0)) + 69.0


def frames_to_time(frames: np.ndarray, sr: float, hop_length: int) -> np.ndarray:
    return np.asanyarray(frames) * hop_length / float(sr)

"""The thirty GTZAN features (Tzanetakis and Cook 2002) of every segment of a song.

Frame-level features are computed once over the whole song and then aggregated per segment,
so the cost does not grow with the number of segments; the spectra behind them are taken a
chunk at a time (spectra.py), so memory stays bounded for long files. Definitions: the package
README.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.ndimage
import scipy.signal

from music_analyzer import dsp
from music_analyzer.spectra import frame_zero_crossings, framewise

TIMBRAL = ["centroid", "rolloff", "flux", "zero_crossings"] + [f"mfcc{i}" for i in range(1, 6)]
FEATURE_NAMES: tuple[str, ...] = tuple(
    [f"{name}_{stat}" for name in TIMBRAL for stat in ("mean", "var")]
    + ["low_energy"]
    + ["beat_A0", "beat_A1", "beat_RA", "beat_P1", "beat_P2", "beat_SUM"]
    + ["pitch_FA0", "pitch_UP0", "pitch_FP0", "pitch_IPO1", "pitch_SUM"]
)
assert len(FEATURE_NAMES) == 30

WINDOW = 512  # analysis window at 22050 Hz (23 ms), as in GTZAN
TEXTURE_FRAMES = 43  # ~1 s texture window
PITCH_FFT = 4096
BEAT_BPM_RANGE = (40.0, 200.0)


@dataclass(frozen=True)
class FrameFeatures:
    """Whole-song frame features; ``timbral`` is (9, frames) at hop WINDOW."""

    timbral: np.ndarray
    rms: np.ndarray
    onset: np.ndarray  # the mean mel spectral flux a frame (librosa's onset strength of the 40-band mel)
    onset_times: np.ndarray  # s, onsets picked from the mean mel spectral flux: how busy the music is
    pitch_frames: np.ndarray  # (128, pitch frames): spectral-peak salience per MIDI note
    sr: int


def frame_features(y: np.ndarray, sr: int) -> FrameFeatures:
    """The frame features of the whole song (spectra taken a chunk at a time, so memory stays flat).

    Parameters
    ----------
    y : np.ndarray
        Mono audio samples, float.
    sr : int
        Sample rate of ``y`` in Hz.

    Returns
    -------
    FrameFeatures
        Per analysis frame: loudness, onset envelope, spectral shape, chroma and the timbre bands
        the segment features summarise.
    """
    mel_bank = dsp.mel_filters(sr, WINDOW, n_mels=40)
    previous: list[np.ndarray] = []

    def timbre(power: np.ndarray) -> np.ndarray:
        spectrum = np.sqrt(power)
        centroid = dsp.spectral_centroid(spectrum, sr, WINDOW)
        rolloff = dsp.spectral_rolloff(spectrum, sr, WINDOW, roll_percent=0.85)
        normalised = spectrum / (spectrum.sum(axis=0, keepdims=True) + 1e-12)
        before = previous[0] if previous else normalised[:, :1]  # the song's first frame has no flux
        flux = np.sqrt((np.diff(np.hstack([before, normalised]), axis=1) ** 2).sum(axis=0, keepdims=True))
        previous[:] = [normalised[:, -1:]]
        rms = dsp.rms_from_magnitude(spectrum, WINDOW)
        return np.vstack([centroid, rolloff, flux, rms, mel_bank @ power])

    rows = framewise(y, WINDOW, WINDOW, timbre)
    centroid, rolloff, flux, rms_all, mel = rows[0], rows[1], rows[2], rows[3], rows[4:]
    zcr = frame_zero_crossings(y, WINDOW, WINDOW)
    mel_db = dsp.power_to_db(mel)
    mfcc = dsp.mfcc(mel_db, n_mfcc=6)[1:6]
    n = min(centroid.size, zcr.size, mfcc.shape[1])
    timbral = np.vstack([centroid[:n], rolloff[:n], flux[:n], zcr[:n], mfcc[:, :n]])
    rms = rms_all[:n]
    flux_envelope = dsp.onset_strength(mel_db)
    onset_times = dsp.frames_to_time(pick_onsets(flux_envelope, sr, WINDOW), sr, WINDOW)
    return FrameFeatures(
        timbral=timbral, rms=rms, onset=flux_envelope, onset_times=onset_times, pitch_frames=_pitch_salience(y, sr), sr=sr
    )


def pick_onsets(envelope: np.ndarray, sr: int, hop_length: int) -> np.ndarray:
    """Onset frames of ``envelope``: librosa.onset.onset_detect with its defaults, in numpy.

    librosa's peak picker is a numba kernel with an on-disk cache that two first runs at once
    corrupt; this is the same rule: frame n is an onset when, on the envelope scaled to 0..1,
    it is the maximum of frames n-pre_max .. n+post_max-1, at least 0.07 above the mean of
    frames n-pre_avg .. n+post_avg-1, and more than ``wait`` frames after the previous onset
    (windows truncated at the ends; 30, 0, 100, 100 and 30 ms as librosa sets them).
    """
    env = envelope - envelope.min() if envelope.size else envelope
    if env.size:
        env = env / (env.max() + np.finfo(env.dtype).tiny)
    if not env.any() or not np.all(np.isfinite(env)):
        return np.zeros(0, dtype=int)
    pre_max, post_max = int(0.03 * sr // hop_length), int(0.00 * sr // hop_length + 1)
    pre_avg, post_avg = int(0.10 * sr // hop_length), int(0.10 * sr // hop_length + 1)
    wait, delta = int(0.03 * sr // hop_length), 0.07
    n = env.size
    index = np.arange(n)
    padded = np.pad(env, (pre_max, post_max), constant_values=-np.inf)
    windows = np.lib.stride_tricks.sliding_window_view(padded, pre_max + post_max)[:n]
    is_max = env == windows.max(axis=1)
    cumulative = np.r_[0.0, np.cumsum(env, dtype=np.float64)]
    lo, hi = np.maximum(index - pre_avg, 0), np.minimum(index + post_avg, n)
    mean = (cumulative[hi] - cumulative[lo]) / (hi - lo)
    peaks: list[int] = []
    last = -wait - 1
    for i in np.flatnonzero(is_max & (env >= mean + delta)).tolist():
        if i > last + wait:
            peaks.append(i)
            last = i
    return np.asarray(peaks, dtype=int)


def _pitch_salience(y: np.ndarray, sr: int) -> np.ndarray:
    """Per frame, the three strongest spectral peaks between 60 Hz and 2 kHz, binned by MIDI note."""
    freqs = dsp.fft_frequencies(sr, PITCH_FFT)
    band = (freqs >= 60.0) & (freqs <= 2000.0)
    notes = np.clip(np.round(dsp.hz_to_midi(freqs[band])).astype(int), 0, 127)

    def salience_of(power: np.ndarray) -> np.ndarray:
        sub = np.sqrt(power[band])
        peaks = (sub[1:-1] > sub[:-2]) & (sub[1:-1] >= sub[2:])
        peak_mag = np.zeros_like(sub)
        peak_mag[1:-1][peaks] = sub[1:-1][peaks]
        top = np.argsort(peak_mag, axis=0)[-3:]
        salience = np.zeros((128, sub.shape[1]))
        cols = np.arange(sub.shape[1])
        floor = 0.05 * (peak_mag.max(axis=0) + 1e-12)
        for row in top:
            mag = peak_mag[row, cols]
            keep = mag > floor
            np.add.at(salience, (notes[row[keep]], cols[keep]), mag[keep])
        return salience

    return framewise(y, PITCH_FFT, PITCH_FFT // 2, salience_of, chunk_frames=1024)


def _running_stats(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    mean = scipy.ndimage.uniform_filter1d(values, TEXTURE_FRAMES, axis=-1, mode="nearest")
    square = scipy.ndimage.uniform_filter1d(values**2, TEXTURE_FRAMES, axis=-1, mode="nearest")
    return mean, np.maximum(square - mean**2, 0.0)


def _beat_histogram(onset: np.ndarray, sr: int) -> np.ndarray:
    fps = sr / WINDOW
    env = onset - onset.mean()
    ac = dsp.autocorrelate(env)
    zero = ac[0] if ac.size and ac[0] > 0 else 1.0
    lags = np.arange(ac.size)
    with np.errstate(divide="ignore"):
        bpm = np.where(lags > 0, 60.0 * fps / np.maximum(lags, 1), np.inf)
    in_range = (bpm >= BEAT_BPM_RANGE[0]) & (bpm <= BEAT_BPM_RANGE[1])
    hist = np.clip(ac / zero, 0.0, None) * in_range
    peaks, _ = scipy.signal.find_peaks(hist)
    order = peaks[np.argsort(hist[peaks])[::-1]]
    first = order[0] if order.size else 0
    second = next((p for p in order[1:] if abs(bpm[p] / bpm[first] - 1.0) > 0.05), first)
    total = hist.sum() + 1e-12
    a0, a1 = hist[first] / total, hist[second] / total
    return np.array([
        a0,
        a1,
        hist[second] / (hist[first] + 1e-12),
        bpm[first] if np.isfinite(bpm[first]) else 0.0,
        bpm[second] if np.isfinite(bpm[second]) else 0.0,
        float(np.clip(ac[lags > 0][in_range[lags > 0]], 0, None).sum() / max(onset.size, 1)),
    ])


def _pitch_histogram(salience: np.ndarray) -> np.ndarray:
    unfolded = salience.sum(axis=1)
    folded = np.zeros(12)
    np.add.at(folded, (7 * (np.arange(128) % 12)) % 12, unfolded)  # circle of fifths
    total = folded.sum()
    if total <= 0:
        return np.zeros(5)
    order = np.argsort(folded)[::-1]
    interval = (order[1] - order[0]) % 12
    return np.array([
        folded[order[0]] / total,
        float(np.argmax(unfolded)),
        float(order[0]),
        float(min(interval, 12 - interval)),
        float(total / max(salience.shape[1], 1)),
    ])


def segment_features(frames: FrameFeatures, bounds: list[tuple[float, float]]) -> np.ndarray:
    """The 30 features of each segment, in FEATURE_NAMES order.

    Parameters
    ----------
    frames : FrameFeatures
        The song's ``frame_features``.
    bounds : list of (float, float)
        Each segment's [start, end) in s.

    Returns
    -------
    np.ndarray
        (n_segments, 30).
    """
    fps = frames.sr / WINDOW
    pitch_fps = frames.sr / (PITCH_FFT // 2)
    mean, var = _running_stats(frames.timbral)
    rms_mean, _ = _running_stats(frames.rms)
    rows = []
    for start, end in bounds:
        a, b = int(start * fps), max(int(start * fps) + 1, int(end * fps))
        timbral = np.column_stack([mean[:, a:b].mean(axis=1), var[:, a:b].mean(axis=1)]).ravel()
        low_energy = float(np.mean(frames.rms[a:b] < rms_mean[a:b]))
        beat = _beat_histogram(frames.onset[a:b], frames.sr)
        pa, pb = int(start * pitch_fps), max(int(start * pitch_fps) + 1, int(end * pitch_fps))
        pitch = _pitch_histogram(frames.pitch_frames[:, pa:pb])
        rows.append(np.concatenate([timbral, [low_energy], beat, pitch]))
    return np.array(rows).reshape(len(bounds), len(FEATURE_NAMES))


def segment_energy(frames: FrameFeatures, bounds: list[tuple[float, float]]) -> tuple[np.ndarray, np.ndarray]:
    """Per segment [start, end) s: loudness (mean RMS level, dB) and onset activity (onsets a second)."""
    fps = frames.sr / WINDOW
    loudness, activity = [], []
    for start, end in bounds:
        a, b = int(start * fps), max(int(start * fps) + 1, int(end * fps))
        loudness.append(float(np.mean(dsp.amplitude_to_db(frames.rms[a:b] + 1e-6, ref=1.0))))
        activity.append(float(np.sum((frames.onset_times >= start) & (frames.onset_times < end)) / max(end - start, 1e-3)))
    return np.asarray(loudness), np.asarray(activity)


def intensity_of(loudness: np.ndarray, activity: np.ndarray) -> np.ndarray:
    """Music intensity in [0, 1] over the segments given: loudness and onset activity, equally.

    Loudness carries the dynamics, onset activity how busy the rhythm is; a dancer feels both as
    energy. Each is scaled to [0, 1] over the segments because the planner matches relative, not
    absolute, intensity.
    """
    return 0.5 * min_max_scale(np.asarray(loudness)) + 0.5 * min_max_scale(np.asarray(activity))


def segment_intensity(frames: FrameFeatures, bounds: list[tuple[float, float]]) -> np.ndarray:
    """Music intensity per segment in [0, 1] over the song (``intensity_of`` its ``segment_energy``)."""
    return intensity_of(*segment_energy(frames, bounds))


def min_max_scale(values: np.ndarray) -> np.ndarray:
    """``values`` mapped linearly onto [0, 1] (all 0.5 when they are all equal)."""
    v = np.asarray(values, dtype=float)
    span = float(v.max() - v.min()) if v.size else 0.0
    return (v - v.min()) / span if span > 1e-12 else np.full(v.size, 0.5)

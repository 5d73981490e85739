"""Ellis's dynamic-programming beat tracker, as librosa.beat.beat_track runs it, in numpy.

The same local score, recursion, last-beat rule and (untrimmed) result as librosa 0.11's
``beat_track(onset_envelope=..., bpm=curve, trim=False)``, frame for frame (tested against it).
Why not call librosa: importing ``librosa.beat`` compiles its uncached numba local-score kernel,
about 4 s in every process, which a three-minute ``dance perform`` cannot afford.
"""

from __future__ import annotations

import librosa
import numpy as np


def local_score(onset_envelope: np.ndarray, frames_per_beat: np.ndarray) -> np.ndarray:
    """The onset envelope (normalised by its standard deviation) smoothed by a Gaussian a
    thirty-second of a beat wide, the beat length taken at each frame."""
    envelope = onset_envelope / (onset_envelope.std(ddof=1) + np.finfo(onset_envelope.dtype).tiny)
    envelope = envelope.astype(float)
    envelope[0] = 0.0  # librosa's kernel leaves the first frame out of every sum
    score = np.empty(envelope.size)
    for period in np.unique(frames_per_beat):
        f = int(period)
        window = np.exp(-0.5 * (np.arange(-f, f + 1) * 32.0 / f) ** 2)
        frames = frames_per_beat == period
        score[frames] = np.convolve(envelope, window, mode="full")[f:f + envelope.size][frames]
    return score


def track(onset_envelope: np.ndarray, bpm: np.ndarray, frame_rate: float, tightness: float = 100.0) -> np.ndarray:
    """Beat frames of ``onset_envelope`` (frames at ``frame_rate`` a second) with the tempo ``bpm``
    at each frame (or one tempo for all)."""
    envelope = np.asarray(onset_envelope)
    if not envelope.any():
        return np.zeros(0, dtype=int)
    bpm = np.broadcast_to(np.asarray(bpm, dtype=float), envelope.shape)
    if np.any(bpm <= 0) or tightness <= 0:
        raise ValueError(f"bpm and tightness must be positive, got bpm min {bpm.min()}, tightness {tightness}")
    frames_per_beat = np.round(frame_rate * 60.0 / bpm)
    score = local_score(envelope, frames_per_beat)
    backlink, cumulative = _recursion(score, frames_per_beat, tightness)
    beats = np.zeros(score.size, dtype=bool)
    n = _last_beat(cumulative)
    while n >= 0:
        beats[n] = True
        n = backlink[n]
    # librosa's trim=False still drops beats on leading and trailing frames of no onset strength
    positive = np.flatnonzero(score > 0)
    if positive.size:
        beats[: positive[0]] = False
        beats[positive[-1] + 1:] = False
    return np.flatnonzero(beats)


def _recursion(score: np.ndarray, frames_per_beat: np.ndarray, tightness: float) -> tuple[np.ndarray, np.ndarray]:
    """For each frame, the best previous beat (backlink, -1 for none) and the cumulative score.

    A frame's predecessors lie at least half a beat back, so the frames of a block shorter than
    the shortest half beat depend only on frames before the block: each block is one array step."""
    n = score.size
    period = frames_per_beat.astype(float)
    latest_all = np.arange(n) - np.round(period / 2).astype(int)
    earliest_all = np.maximum(np.arange(n) - (2 * period).astype(int), 0)
    log_period = np.log(period)
    backlink = np.full(n, -1, dtype=int)
    cumulative = np.empty(n)
    block = max(1, int(np.round(period.min() / 2)))
    for start in range(0, n, block):
        frames = np.arange(start, min(start + block, n))
        latest, earliest = latest_all[frames], earliest_all[frames]
        width = max(int((latest - earliest).max()) + 1, 1)
        # latest first: on ties the closest predecessor wins, as in librosa's loop
        candidates = latest[:, None] - np.arange(width)[None, :]
        valid = (candidates >= earliest[:, None]) & (candidates >= 0)
        safe = np.where(valid, candidates, 0)
        gap = np.where(valid, frames[:, None] - safe, 1)
        values = np.where(valid, cumulative[safe] - tightness * (np.log(gap) - log_period[frames, None]) ** 2, -np.inf)
        best = np.argmax(values, axis=1)
        found = valid[np.arange(frames.size), best]
        cumulative[frames] = score[frames] + np.where(found, values[np.arange(frames.size), best], 0.0)
        backlink[frames] = np.where(found, safe[np.arange(frames.size), best], -1)
    # until the first frame of a clear onset, no frame links back (librosa's first-beat rule)
    strong = np.flatnonzero(score >= 0.01 * score.max())
    backlink[: strong[0] if strong.size else n] = -1
    return backlink, cumulative


def _last_beat(cumulative: np.ndarray) -> int:
    """The last local maximum of the cumulative score above half the median of its local maxima."""
    peaks = librosa.util.localmax(cumulative)
    if not peaks.any():
        return cumulative.size - 1
    threshold = 0.5 * np.median(cumulative[peaks])
    above = np.flatnonzero(peaks & (cumulative >= threshold))
    return int(above[-1]) if above.size else cumulative.size - 1

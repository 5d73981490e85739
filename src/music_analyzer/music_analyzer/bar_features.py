"""What the bar network hears: one vector a beat, so that bars are a few steps long whatever the
tempo (beat-synchronous features, as Krebs, Böck and Widmer track downbeats).

For the span of each beat (to the next beat; the last one a median period), from the frames of
beat_features: the chroma and the bass chroma (the lowest two octaves) of the semitone bands,
each relative to its mean, and how much each changed from the beat before (chords and bass
notes change on bar lines); the loudness of 16 mel band groups (the beat's sound); the rise
of 8 mel band groups in the beat's first quarter (its accent); the frame network's beat and
bar-line probabilities at the beat; and the beat's rhythm pattern, where in it notes start.
"""

from __future__ import annotations

import numpy as np

from music_analyzer.beat_features import N_MELS, SEMITONE_LOW, SEMITONES

SUBDIVISIONS = 12  # twelfths of a beat: its halves, thirds, quarters and sixths
N_BAR_FEATURES = 12 + 12 + 2 + 16 + 8 + 2 + SUBDIVISIONS
BASS_SEMITONES = 24


def _fold(bands: np.ndarray) -> np.ndarray:
    """(SEMITONES or fewer, n) semitone bands to (12, n) pitch classes (C first)."""
    classes = np.zeros((12, bands.shape[1]))
    for k in range(bands.shape[0]):
        classes[(SEMITONE_LOW + k) % 12] += bands[k]
    return classes - classes.mean(axis=0, keepdims=True)


def rhythm_pattern(rise: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """(SUBDIVISIONS, beats) where in each beat notes start: the strongest ``rise`` (summed over the
    bands, (frames,)) in each twelfth of the beat, over the song's mean rise. A long note on a
    bar line and the run of short ones after it tell the bar's phase when no accent does."""
    if starts.size == 0 or rise.size == 0:
        return np.zeros((SUBDIVISIONS, starts.size))
    edges = starts[None, :] + (ends - starts)[None, :] * np.arange(SUBDIVISIONS + 1)[:, None] / SUBDIVISIONS
    lo = np.floor(edges[:-1]).astype(int)
    hi = np.maximum(np.floor(edges[1:]).astype(int), lo + 1)
    top = rise.size - 1
    window = np.clip(lo[..., None] + np.arange(int((hi - lo).max()))[None, None, :], 0, top)
    values = np.where(window < hi[..., None], rise[window], -np.inf).max(axis=-1)
    return values / (rise.mean() + 1e-6)


def reads_rhythm(inputs: int) -> bool:
    """Whether a bar network reading ``inputs`` rows reads the rhythm pattern (the shipped causal
    one does not); ValueError for a row count no bar network reads."""
    if inputs not in (N_BAR_FEATURES, N_BAR_FEATURES - SUBDIVISIONS):
        raise ValueError(f"a bar network reads {N_BAR_FEATURES} or {N_BAR_FEATURES - SUBDIVISIONS} rows, not {inputs}")
    return inputs == N_BAR_FEATURES


def bar_features(values: np.ndarray, beat: np.ndarray, downbeat: np.ndarray, beat_frames: np.ndarray,
                 rhythm: bool = True) -> np.ndarray:
    """(N_BAR_FEATURES, beats) from the beat features ``values`` ((N_FEATURES, frames)), the frame
    network's ``beat`` and ``downbeat`` probabilities and the beats' (fractional) frames; without
    ``rhythm``, the rows before the rhythm pattern only (what a network trained without it reads)."""
    frames = values.shape[1]
    starts = np.clip(np.round(beat_frames).astype(int), 0, max(frames - 1, 0))
    period = int(np.median(np.diff(starts))) if starts.size > 1 else 25
    ends = np.minimum(np.r_[starts[1:], starts[-1] + period] if starts.size else starts, frames)
    ends = np.maximum(ends, starts + 1)
    cumulative = np.concatenate([np.zeros((values.shape[0], 1)), np.cumsum(values, axis=1, dtype=np.float64)], axis=1)

    def mean_over(rows: slice, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return (cumulative[rows, b] - cumulative[rows, a]) / np.maximum(b - a, 1)

    spans = mean_over(slice(0, values.shape[0]), starts, ends)
    chroma = _fold(spans[2 * N_MELS: 2 * N_MELS + SEMITONES])
    bass = _fold(spans[2 * N_MELS: 2 * N_MELS + BASS_SEMITONES])

    def change(x: np.ndarray) -> np.ndarray:
        return np.r_[0.0, np.abs(np.diff(x, axis=1)).sum(axis=0)]

    loudness = spans[:N_MELS].reshape(16, N_MELS // 16, -1).mean(axis=1)
    quarter = np.maximum((ends - starts) // 4, 1)
    accent = mean_over(slice(N_MELS, 2 * N_MELS), starts, np.minimum(starts + quarter, frames))
    accent = accent.reshape(8, N_MELS // 8, -1).mean(axis=1)
    near = np.clip(starts[:, None] + np.arange(-1, 2)[None, :], 0, max(frames - 1, 0))
    probabilities = np.vstack([beat[near].max(axis=1), downbeat[near].max(axis=1)])
    rows = [chroma, bass, change(chroma), change(bass), loudness, accent, probabilities]
    if rhythm:
        rows.append(rhythm_pattern(values[N_MELS: 2 * N_MELS].sum(axis=0), starts, ends))
    return np.vstack(rows).astype(np.float32)

"""What the bar network hears: one vector a beat, so that bars are a few steps long whatever the
tempo (beat-synchronous features, as Krebs, Böck and Widmer track downbeats).

For the span of each beat (to the next beat; the last one a median period), from the frames of
beat_features: the chroma and the bass chroma (the lowest two octaves) of the semitone bands,
each relative to its mean, and how much each changed from the beat before (chords and bass
notes change on bar lines); the loudness of 16 mel band groups (the beat's sound); the rise
of 8 mel band groups in the beat's first quarter (its accent); the frame network's beat and
bar-line probabilities at the beat; the beat's rhythm pattern, where in it notes start; its key
agreement, how alike its pitch classes (and its bass's) are to the whole song's; and its chord
rows, how few pitch classes the two and the four beats from it hold (a window that starts on a
chord change holds one chord, one that straddles it two). The shipped offline bar network reads
every row but the key agreement and the chord rows, the shipped causal one neither these nor
the rhythm pattern; the key agreement and the chord rows read the whole song or the beats after
the one they describe, so a causal network never reads them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from music_analyzer.beat_features import N_MELS, SEMITONE_LOW, SEMITONES

SUBDIVISIONS = 12  # twelfths of a beat: its halves, thirds, quarters and sixths
KEY_ROWS, CHORD_ROWS = 2, 4
_SOUND_ROWS = 12 + 12 + 2 + 16 + 8  # chroma, bass chroma, their changes, loudness, accent
PROBABILITY_ROWS = slice(_SOUND_ROWS, _SOUND_ROWS + 2)  # the frame network's beat and bar-line probabilities at the beat
N_BAR_FEATURES = _SOUND_ROWS + 2 + SUBDIVISIONS  # the shipped offline bar network's rows
BASS_SEMITONES = 24


@dataclass(frozen=True)
class BarLayout:
    """Which of the optional rows a bar network reads, in this order: the rhythm pattern, the key
    agreement, the chord rows."""

    rhythm: bool = True
    key: bool = False
    chords: bool = False

    @property
    def rows(self) -> int:
        return N_BAR_FEATURES - SUBDIVISIONS * (not self.rhythm) + KEY_ROWS * self.key + CHORD_ROWS * self.chords


SHIPPED = BarLayout()  # what the shipped offline bar network reads
TONAL = BarLayout(key=True, chords=True)  # scripts/train_beat_network.py --tonal
LAYOUTS = (SHIPPED, BarLayout(rhythm=False), TONAL, BarLayout(chords=True))


def _fold(bands: np.ndarray) -> np.ndarray:
    """(SEMITONES or fewer, n) semitone bands to (12, n) pitch classes (C first), each column relative to its mean."""
    classes = np.zeros((12, bands.shape[1]))
    for k in range(bands.shape[0]):
        classes[(SEMITONE_LOW + k) % 12] += bands[k]
    return classes - classes.mean(axis=0, keepdims=True)


def key_agreement(chroma: np.ndarray) -> np.ndarray:
    """(beats,) the cosine of each column of ``chroma`` ((12, beats), each relative to its mean)
    with their mean: how alike each beat's pitch classes are to the song's, whatever its key."""
    profile = chroma.mean(axis=1)
    norms = np.linalg.norm(chroma, axis=0) * np.linalg.norm(profile) + 1e-9
    return (profile @ chroma) / norms


def window_concentration(classes: np.ndarray, length: int) -> np.ndarray:
    """(beats,) how few pitch classes the ``length`` beats from each beat on hold: 12 times the sum
    of the squared shares of ``classes`` ((12, beats), >= 0) summed over the window, less 1 (0 for
    all twelve alike, 11 for one alone); the windows at the song's end are shorter."""
    n = classes.shape[1]
    cumulative = np.concatenate([np.zeros((12, 1)), np.cumsum(classes, axis=1)], axis=1)
    window = cumulative[:, np.minimum(np.arange(n) + length, n)] - cumulative[:, :n]
    share = window / (window.sum(axis=0, keepdims=True) + 1e-9)
    return 12.0 * (share ** 2).sum(axis=0) - 1.0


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


def bar_layout(inputs: int) -> BarLayout:
    """The layout of a bar network reading ``inputs`` rows; ValueError for a row count no bar
    network reads."""
    for layout in LAYOUTS:
        if layout.rows == inputs:
            return layout
    raise ValueError(f"a bar network reads {', '.join(str(layout.rows) for layout in LAYOUTS)} rows, not {inputs}")


def bar_features(values: np.ndarray, beat: np.ndarray, downbeat: np.ndarray, beat_frames: np.ndarray,
                 layout: BarLayout = SHIPPED) -> np.ndarray:
    """(layout.rows, beats) from the beat features ``values`` ((N_FEATURES, frames)), the frame
    network's ``beat`` and ``downbeat`` probabilities and the beats' (fractional) frames: the rows
    every bar network reads, then the rhythm pattern, the key agreement and the chord rows as
    ``layout`` asks."""
    frames = values.shape[1]
    starts = np.clip(np.round(beat_frames).astype(int), 0, max(frames - 1, 0))
    period = int(np.median(np.diff(starts))) if starts.size > 1 else 25
    ends = np.minimum(np.r_[starts[1:], starts[-1] + period] if starts.size else starts, frames)
    ends = np.maximum(ends, starts + 1)
    cumulative = np.concatenate([np.zeros((values.shape[0], 1)), np.cumsum(values, axis=1, dtype=np.float64)], axis=1)

    def mean_over(rows: slice, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return (cumulative[rows, b] - cumulative[rows, a]) / np.maximum(b - a, 1)

    spans = mean_over(slice(0, values.shape[0]), starts, ends)
    semitones = spans[2 * N_MELS: 2 * N_MELS + SEMITONES]
    chroma, bass = _fold(semitones), _fold(semitones[:BASS_SEMITONES])

    def change(x: np.ndarray) -> np.ndarray:
        return np.r_[0.0, np.abs(np.diff(x, axis=1)).sum(axis=0)]

    loudness = spans[:N_MELS].reshape(16, N_MELS // 16, -1).mean(axis=1)
    quarter = np.maximum((ends - starts) // 4, 1)
    accent = mean_over(slice(N_MELS, 2 * N_MELS), starts, np.minimum(starts + quarter, frames))
    accent = accent.reshape(8, N_MELS // 8, -1).mean(axis=1)
    near = np.clip(starts[:, None] + np.arange(-1, 2)[None, :], 0, max(frames - 1, 0))
    probabilities = np.vstack([beat[near].max(axis=1), downbeat[near].max(axis=1)])
    rows = [chroma, bass, change(chroma), change(bass), loudness, accent, probabilities]
    if layout.rhythm:
        rows.append(rhythm_pattern(values[N_MELS: 2 * N_MELS].sum(axis=0), starts, ends))
    if layout.key:
        rows.append(np.vstack([key_agreement(chroma), key_agreement(bass)]))
    if layout.chords:
        rows.append(chord_rows(chroma, bass))
    return np.vstack(rows).astype(np.float32)


def chord_rows(chroma: np.ndarray, bass: np.ndarray) -> np.ndarray:
    """(CHORD_ROWS, beats) from the chroma and the bass chroma ((12, beats) each): the concentration
    of the pitch classes over the two and the four beats from each beat, of the chroma, then of the bass."""
    every, low = (x - x.min(axis=0, keepdims=True) for x in (chroma, bass))  # each beat's quietest pitch class at 0
    return np.vstack([window_concentration(every, 2), window_concentration(every, 4),
                      window_concentration(low, 2), window_concentration(low, 4)])

"""Where a melody played alone puts its bar lines: its notes, and a model of where in the bar a
note falls.

A tune played alone (a fiddle reel, a flute hornpipe: no drums, no bass, no chords) gives the bar
network little to hear. In a two-beat bar of even notes it is often sure of the wrong beat.
A player knows the bar line from the phrase: the run of notes that leads into it, the
leaps, the long notes. So, for a song whose sound is one melody alone:

1. ``transcribe``: a note at each peak of the beat features' rise, its pitch the peak of a
   harmonic-sum salience (six harmonics of each semitone) over a 2048-point spectrum;
2. ``note_features``: per note, over the six notes before and after it, the time to the next
   onset in beats (log2, against the tune's median) and the pitch-class step;
3. ``MelodyModel``: a small network (scripts/train_melody_model.py: the development side's
   folk tunes, from their scores, none of the validation files) gives each note's
   probability of starting a bar, of starting a beat, and of falling between beats;
4. ``bar_shift``: the shift of the decoded bar positions under which the notes are most
   likely, kept only when it beats the decoded one by MARGIN nats a note.

The model learnt bar lines from scores, so it hears the bar phase of a tune as its notation
has it; it is not asked for the meter (it tells two from four beats a bar worse than the bar
network; ``melody_meter`` reads the rhythm and the phrases for that).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from music_analyzer import dsp
from music_analyzer.beat_features import FMAX, FMIN, FPS, HOP, N_FFT, N_MELS, SR
from music_analyzer.spectra import framewise

MODEL = Path(__file__).resolve().parent / "models" / "melody_mlp.npz"
CONTEXT = 6  # notes each side of the one described
PITCH_FFT = N_FFT  # the beat features' spectrogram: beat_features(salience_rows=salience_rows) reads it once for both
PITCH_LOW, PITCH_HIGH = 43, 100  # MIDI G2 .. D#7: the candidate fundamentals
HARMONICS, HARMONIC_DECAY = 6, 0.85
MIN_GAP = 3  # frames between two onsets (60 ms)
# a melody alone: a clear pitch at most loud frames and little sound under 150 Hz (on the
# development validation songs every MMA groove and Blupi song falls outside, 99 of 121 tunes in)
CLARITY_MIN, BASS_SHARE_MAX, BASS_HZ = 1.75, 0.08, 150.0
MIN_NOTES = 16
MARGIN = 0.1  # nats a note by which a shifted bar phase must beat the decoded one
BETWEEN, BEAT, BAR_LINE = 0, 1, 2  # the model's classes


@dataclass(frozen=True)
class Notes:
    """A song's transcribed notes and what says whether they are a melody alone."""

    onsets: np.ndarray  # s
    pitches: np.ndarray  # MIDI note numbers
    clarity: float  # median over loud frames of the strongest pitch's salience over the next twelve's
    bass_share: float  # share of the loud frames' mel magnitude under BASS_HZ

    @property
    def melody_alone(self) -> bool:
        return self.clarity > CLARITY_MIN and self.bass_share < BASS_SHARE_MAX and self.onsets.size >= MIN_NOTES


@functools.cache
def _harmonic_bank() -> tuple[np.ndarray, np.ndarray]:
    """(pitches, (pitches, bins) weights): each candidate fundamental's harmonics, linearly
    interpolated between the bins they fall between."""
    pitches = np.arange(PITCH_LOW, PITCH_HIGH)
    bins = PITCH_FFT // 2 + 1
    bank = np.zeros((pitches.size, bins), dtype=np.float32)
    f0 = 440.0 * 2.0 ** ((pitches - 69) / 12.0)
    for h in range(1, HARMONICS + 1):
        position = f0 * h * PITCH_FFT / SR
        inside = position < bins - 1
        low = np.floor(position[inside]).astype(int)
        frac = (position[inside] - low).astype(np.float32)
        rows = np.flatnonzero(inside)
        weight = HARMONIC_DECAY ** (h - 1)
        np.add.at(bank, (rows, low), weight * (1.0 - frac))
        np.add.at(bank, (rows, low + 1), weight * frac)
    return pitches, bank


def salience_rows(power: np.ndarray) -> np.ndarray:
    """(pitches, frames) harmonic-sum salience of a PITCH_FFT-point power spectrogram."""
    return _harmonic_bank()[1] @ np.sqrt(np.sqrt(power))


def salience(y: np.ndarray) -> np.ndarray:
    """(pitches, frames) harmonic-sum salience of mono ``y`` at SR, frames as beat_features'."""
    return framewise(np.asarray(y, dtype=np.float32), PITCH_FFT, HOP, salience_rows)


def onset_frames(features: np.ndarray) -> np.ndarray:
    """Frames where the beat features' summed rise peaks (within 2 frames, above its local mean)."""
    rise = features[N_MELS:2 * N_MELS].sum(axis=0)
    if rise.size == 0:
        return np.zeros(0, dtype=int)
    padded = np.pad(rise, 10, mode="edge")
    windows = np.lib.stride_tricks.sliding_window_view(padded, 5)[8:8 + rise.size]
    local_mean = np.convolve(padded, np.ones(21) / 21, mode="valid")
    peaks = np.flatnonzero((rise >= windows.max(axis=1)) & (rise > local_mean + 0.1 * rise.std())
                           & (rise > 0.02 * rise.max()))
    kept: list[int] = []
    for p in peaks:
        if kept and p - kept[-1] < MIN_GAP:
            if rise[p] > rise[kept[-1]]:
                kept[-1] = int(p)
            continue
        kept.append(int(p))
    return np.array(kept, dtype=int)


def _bass_share(features: np.ndarray, loud: np.ndarray) -> float:
    centres = dsp.mel_to_hz(np.linspace(dsp.hz_to_mel(FMIN), dsp.hz_to_mel(FMAX), N_MELS + 2))[1:-1]
    magnitude = np.expm1(features[:N_MELS][:, loud])
    return float(magnitude[centres < BASS_HZ].sum() / (magnitude.sum() + 1e-9))


def transcribe(y: np.ndarray, features: np.ndarray, pitch_salience: np.ndarray | None = None) -> Notes:
    """The notes of mono ``y`` at SR, whose beat features (beat_features(y).values) are ``features``
    and whose ``salience(y)`` is ``pitch_salience`` when it was computed with them."""
    pitches, _ = _harmonic_bank()
    sal = salience(y) if pitch_salience is None else pitch_salience
    frames = min(sal.shape[1], features.shape[1])
    onsets = onset_frames(features[:, :frames])
    chosen = []
    for i, f in enumerate(onsets):
        end = onsets[i + 1] if i + 1 < onsets.size else f + 6
        a, b = f + 1, min(frames, max(f + 2, min(end, f + 4)))  # the note's first frames, before the next
        if a >= frames:
            break
        chosen.append(int(pitches[int(np.argmax(sal[:, a:b].mean(axis=1)))]))
    total = np.expm1(features[:N_MELS, :frames]).sum(axis=0)
    loud = total > 0.05 * np.percentile(total, 90) if frames else np.zeros(0, dtype=bool)
    ranked = np.sort(sal[:, :frames][:, loud], axis=0)
    clarity = float(np.median(ranked[-1] / (ranked[-13:-1].mean(axis=0) + 1e-9))) if ranked.size else 0.0
    return Notes(onsets=onsets[:len(chosen)] / FPS, pitches=np.array(chosen, dtype=int), clarity=clarity,
                 bass_share=_bass_share(features[:, :frames], loud) if loud.any() else 1.0)


def note_features(onsets: np.ndarray, pitches: np.ndarray) -> np.ndarray:
    """(notes, 13 + 13 + 12 * 13 + 1) features of notes at ``onsets`` (in beats) with ``pitches``
    (MIDI): for each of the 13 notes around one, its time to the next onset (log2 beats, less the
    tune's median; 0 outside the tune), whether it is inside the tune, and its pitch-class step
    from the note before (one-hot, -6..5 semitones); last the tune's median (log2 beats)."""
    n = onsets.size
    step = np.diff(onsets)
    ioi = np.append(step, np.median(step) if step.size else 1.0)
    log_ioi = np.log2(np.clip(ioi, 1 / 16, 8))
    median = float(np.median(log_ioi))
    pc_step = (np.diff(pitches, prepend=pitches[:1]) + 6) % 12 - 6
    index = np.arange(n)[:, None] + np.arange(-CONTEXT, CONTEXT + 1)[None, :]
    inside = (index >= 0) & (index < n)
    index = np.clip(index, 0, max(n - 1, 0))
    rhythm = np.where(inside, log_ioi[index] - median, 0.0)
    steps = np.where(inside, pc_step[index], 99)
    one_hot = np.concatenate([(steps == k) for k in range(-6, 6)], axis=1)
    return np.concatenate([rhythm, inside, one_hot, np.full((n, 1), median)], axis=1).astype(np.float32)


@dataclass(frozen=True)
class MelodyModel:
    """A two-layer network (ReLU, softmax) over standardised note features, with the classes'
    share of the training notes (their prior)."""

    mean: np.ndarray
    scale: np.ndarray
    weights: tuple[np.ndarray, ...]
    biases: tuple[np.ndarray, ...]
    prior: np.ndarray

    @classmethod
    def load(cls, path: Path = MODEL) -> MelodyModel:
        with np.load(path) as z:
            layers = int(z["layers"])
            return cls(mean=z["mean"], scale=z["scale"], weights=tuple(z[f"w{k}"] for k in range(layers)),
                       biases=tuple(z[f"b{k}"] for k in range(layers)), prior=z["prior"])

    def save(self, path: Path, **recipe: str) -> None:
        arrays: dict[str, Any] = {"mean": self.mean, "scale": self.scale, "prior": self.prior,
                                         "layers": np.array(len(self.weights))}
        arrays |= {f"w{k}": w for k, w in enumerate(self.weights)} | {f"b{k}": b for k, b in enumerate(self.biases)}
        arrays |= {k: np.array(v) for k, v in recipe.items()}
        with open(path, "wb") as file:
            np.savez(file, **arrays)

    def log_likelihood_ratio(self, features: np.ndarray) -> np.ndarray:
        """(notes, 3) log p(class | note) - log p(class): how much each note says for each class."""
        x = (features - self.mean) / self.scale
        for w, b in zip(self.weights[:-1], self.biases[:-1]):
            x = np.maximum(x @ w + b, 0.0)
        logits = x @ self.weights[-1] + self.biases[-1]
        logits = logits - logits.max(axis=1, keepdims=True)
        log_p = logits - np.log(np.exp(logits).sum(axis=1, keepdims=True))
        return log_p - np.log(self.prior)[None, :]


@functools.cache
def load_model() -> MelodyModel:
    return MelodyModel.load(MODEL)


def grid_classes(onsets: np.ndarray, beats: np.ndarray, positions: np.ndarray, tolerance: float = 0.12) -> np.ndarray:
    """Each note's class under a grid: BAR_LINE or BEAT within ``tolerance`` of a beat's period
    of a beat (at position 0 or not), else BETWEEN."""
    k = np.clip(np.searchsorted(beats, onsets), 1, beats.size - 1)
    nearest = np.where(onsets - beats[k - 1] < beats[k] - onsets, k - 1, k)
    period = float(np.median(np.diff(beats)))
    on_beat = np.abs(onsets - beats[nearest]) < tolerance * period
    return np.where(on_beat, np.where(positions[nearest] == 0, BAR_LINE, BEAT), BETWEEN)


def shift_scores(ratio: np.ndarray, onsets: np.ndarray, beats: np.ndarray, positions: np.ndarray,
                 beats_per_bar: int) -> np.ndarray:
    """(beats_per_bar,) how much the notes (at ``onsets``, their ``ratio`` from
    MelodyModel.log_likelihood_ratio) say for each shift of the bar positions of the beats."""
    rows = np.arange(onsets.size)
    return np.array([ratio[rows, grid_classes(onsets, beats, (positions + s) % beats_per_bar)].sum()
                     for s in range(beats_per_bar)])


def bar_shift(notes: Notes, beats: np.ndarray, positions: np.ndarray, beats_per_bar: int,
              model: MelodyModel | None = None) -> int:
    """How many beats to add to each of ``positions`` (beats at ``beats``, s) for the bar lines a
    melody alone implies: 0 unless the song is one (``Notes.melody_alone``) and a shift beats the
    decoded phase by MARGIN nats a note."""
    if not notes.melody_alone or beats.size < 4 or beats_per_bar < 2 or positions.max() >= beats_per_bar:
        return 0  # not a melody alone, too short, or in more than one meter
    period = float(np.median(np.diff(beats)))
    ratio = (model or load_model()).log_likelihood_ratio(note_features(notes.onsets / period, notes.pitches))
    scores = shift_scores(ratio, notes.onsets, beats, positions, beats_per_bar)
    best = int(np.argmax(scores))
    return best if (scores[best] - scores[0]) / notes.onsets.size > MARGIN else 0

"""How many beats a bar a melody alone implies, when the bar network hears two.

A strathspey (4/4: a dotted pair a beat, snaps) and a slip jig (9/8: three dotted quarters a
bar) played alone give the bar network little to hear, and it decodes two beats a bar. The
rhythm and the phrases tell them apart: a strathspey's beats split 3:1 where a reel's split
in even halves and quarters, and a slip jig's tune repeats every three beats or twelve where a
jig's repeats every two or eight. So, for a melody alone (``melody.Notes.melody_alone``)
decoded in two:

1. ``rhythm_features``: of the notes' inter-onset intervals in beats, the shares whose
   fraction of a beat is about 0, 1/4 or 3/4, 1/3 or 2/3, and 1/2; the notes a beat (log2);
   and how alike beats ``LAGS`` apart are (each beat's pitch classes and onset phases, cosine
   similarity, less its mean over the lags);
2. ``MeterModel``: a logistic regression over those (scripts/train_meter_model.py: the
   development side's melodies alone as the tracker hears them, none of the validation files)
   gives the chance of 2, 3 and 4 beats a bar;
3. ``melody_meter``: 3 or 4 where the model gives it more than THRESHOLD; the bar decoder
   then finds the bar phase in that meter.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from music_analyzer.melody import Notes

MODEL = Path(__file__).resolve().parent / "models" / "melody_meter.npz"
LAGS = (2, 3, 4, 6, 8, 12, 16, 24, 32)  # beats
PHASES = 8  # onset phase bins a beat
FRACTION_TOLERANCE = 0.06  # beats
THRESHOLD = 0.8  # the chance of another meter than two that makes it the song's
DECODED = 2  # the meter the model is asked to reconsider
N_FEATURES = 5 + len(LAGS)
MIN_BEATS = 16


def rhythm_features(onsets: np.ndarray, pitches: np.ndarray, beats: np.ndarray) -> np.ndarray:
    """(N_FEATURES,) what the notes at ``onsets`` (s) with ``pitches`` (MIDI) say about the
    grouping of the beats at ``beats`` (s): see the module's docstring."""
    period = float(np.median(np.diff(beats)))
    fraction = (np.diff(onsets) / period) % 1.0

    def near(*targets: float) -> float:
        return float(np.mean(np.any([np.abs(fraction - t) < FRACTION_TOLERANCE for t in targets], axis=0)))

    rhythm = [near(0.0, 1.0), near(0.25, 0.75), near(1 / 3, 2 / 3), near(0.5), float(np.log2(onsets.size / beats.size))]
    beat = np.clip(np.searchsorted(beats, onsets + 0.1 * period) - 1, 0, beats.size - 1)
    phase = np.clip(((onsets - beats[beat]) / period * PHASES).astype(int), 0, PHASES - 1)
    profile = np.zeros((beats.size, 12 + PHASES))
    np.add.at(profile, (beat, pitches % 12), 1.0)
    np.add.at(profile, (beat, 12 + phase), 1.0)
    profile /= np.linalg.norm(profile, axis=1, keepdims=True) + 1e-9
    alike = np.array([np.mean(np.sum(profile[:-lag] * profile[lag:], axis=1)) if beats.size > lag + 4 else 0.0  # too short a song to repeat at that lag
                      for lag in LAGS])
    return np.concatenate([rhythm, alike - alike.mean()])


@dataclass(frozen=True)
class MeterModel:
    """A multinomial logistic regression over standardised ``rhythm_features``."""

    mean: np.ndarray
    scale: np.ndarray
    coef: np.ndarray  # (meters, N_FEATURES)
    intercept: np.ndarray  # (meters,)
    meters: np.ndarray  # (meters,) beats a bar of each row

    @classmethod
    def load(cls, path: Path = MODEL) -> MeterModel:
        with np.load(path) as z:
            return cls(mean=z["mean"], scale=z["scale"], coef=z["coef"], intercept=z["intercept"], meters=z["meters"])

    def save(self, path: Path, **recipe: str) -> None:
        arrays: dict[str, Any] = {"mean": self.mean, "scale": self.scale, "coef": self.coef, "intercept": self.intercept,
                                  "meters": self.meters}
        arrays |= {k: np.array(v) for k, v in recipe.items()}
        with open(path, "wb") as file:
            np.savez(file, **arrays)

    def probabilities(self, features: np.ndarray) -> np.ndarray:
        """(meters,) the chance of each of ``meters`` for one song's ``rhythm_features``."""
        logits = self.coef @ ((features - self.mean) / self.scale) + self.intercept
        p = np.exp(logits - logits.max())
        return p / p.sum()

    def choose(self, features: np.ndarray, decoded: int) -> int:
        """The meter whose chance for ``features`` is above THRESHOLD, else ``decoded``."""
        p = self.probabilities(features)
        best = int(np.argmax(p))
        return int(self.meters[best]) if p[best] > THRESHOLD else decoded


@functools.cache
def load_model() -> MeterModel:
    return MeterModel.load(MODEL)


def melody_meter(notes: Notes, beats: np.ndarray, beats_per_bar: int, model: MeterModel | None = None) -> int:
    """The beats a bar of a song decoded in ``beats_per_bar`` at ``beats`` (s): the model's 3 or 4
    for a melody alone decoded in two, where it gives that more than THRESHOLD; else
    ``beats_per_bar``."""
    if beats_per_bar != DECODED or not notes.melody_alone or beats.size < MIN_BEATS:
        return beats_per_bar
    return (model or load_model()).choose(rhythm_features(notes.onsets, notes.pitches, beats), beats_per_bar)

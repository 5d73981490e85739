"""A slow tempo drift laid over a rendered song and its truth, as a band or a DJ's hand would
bring: the tempo is r(t) = 1 + amplitude sin(2 pi t / period + phase) times the score's, so
the beats wander by up to ``amplitude`` of the tempo and back. The corpus renders MIDI at the
score's exact tempo; this checks that the tracker's choices do not depend on that.

The audio is resampled along the warped time (its pitch follows the tempo, by at most
amplitude: 0.5 semitone at 3 %), and the truth's times map through the same warp.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from music_analyzer.corpus.truth import Truth


@dataclass(frozen=True)
class TempoDrift:
    amplitude: float  # of the tempo, e.g. 0.03
    period: float  # s
    phase: float = 0.0  # rad

    def __post_init__(self) -> None:
        if not 0.0 < self.amplitude < 0.5 or self.period <= 0.0:
            raise ValueError(f"tempo drift: amplitude in (0, 0.5) and a positive period expected, got {self.amplitude}, {self.period}")

    def score_time(self, t: np.ndarray) -> np.ndarray:
        """The score's time heard at time ``t`` of the drifted song: the integral of r."""
        w = 2.0 * math.pi / self.period
        return t - self.amplitude / w * (np.cos(w * t + self.phase) - math.cos(self.phase))

    def apply(self, audio: np.ndarray, sr: int, truth: Truth) -> tuple[np.ndarray, Truth]:
        """The drifted audio (mono, at ``sr``) and its truth."""
        length = audio.size / sr
        t = np.arange(0.0, length / (1.0 - self.amplitude), 1.0 / sr)
        heard = self.score_time(t)
        t, heard = t[heard < length - 1.0 / sr], heard[heard < length - 1.0 / sr]
        drifted = np.interp(heard * sr, np.arange(audio.size), audio).astype(np.float32)

        def when(times: np.ndarray) -> np.ndarray:  # the score's times, as heard in the drifted song
            return np.interp(np.asarray(times, dtype=float), heard, t)

        sections = [(float(when(np.array(a))), float(when(np.array(b))), label) for a, b, label in truth.sections]
        return drifted, Truth(when(truth.beats), when(truth.downbeats), truth.beats_per_bar, sections)

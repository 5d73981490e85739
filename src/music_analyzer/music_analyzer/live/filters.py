"""Forward filtering of the beat and bar models of dbn.py: the same hidden Markov models, run one
step at a time on what has been heard so far (madmom's online mode does the same for beats).

The beat filter keeps P(period, position | activations so far) over the bar-pointer states, one
frame a step; from it, the frames until the next beat start. The bar filter keeps P(meter,
position | bar-line probabilities so far), one beat a step.
"""

from __future__ import annotations

import numpy as np

from music_analyzer.dbn import (
    METER_PRIOR,
    METERS,
    TEMPO_PRIOR_WEIGHT,
    TINY,
    BarDecoder,
    beat_state_space,
    tempo_log_prior,
    tempo_transitions,
)

MODE_SWITCH = 0.5  # another tempo reading takes over when the one followed has less than half its probability
TEMPO_SPREAD = 0.1  # the next beat is read from the periods within 10 % of the most probable one


class BeatFilter:
    """P(state | activations so far) of the bar-pointer beat model at ``fps``."""

    def __init__(self, fps: float = 50.0, min_bpm: float = 55.0, max_bpm: float = 215.0,
                 transition_lambda: float = 100.0, observation_lambda: float = 16.0,
                 tempo_prior_weight: float = TEMPO_PRIOR_WEIGHT) -> None:
        self.fps = fps
        self.observation_lambda = observation_lambda
        self.space = beat_state_space(fps, min_bpm, max_bpm, observation_lambda)
        self.transitions = np.exp(tempo_transitions(self.space.intervals, transition_lambda))  # (tempi, tempi)
        self.remaining = (np.repeat(self.space.intervals, self.space.intervals) - self.space.position).astype(int)
        self.periods = np.repeat(self.space.intervals, self.space.intervals).astype(float)
        # a beat's peak is the middle of the positions that observe it, not their first
        self.peak_offset = np.repeat((self.space.beat_positions - 1) / 2.0, self.space.intervals)
        intervals = self.space.intervals.astype(float)
        self._near_tempo = (np.abs(intervals[None, :] / intervals[:, None] - 1.0) <= TEMPO_SPREAD).astype(float)
        # each beat started weighs p(tempo)^w, as in the offline decoder (dbn.BeatDecoder)
        self.beat_weight = np.exp(tempo_prior_weight * tempo_log_prior(60.0 * fps / intervals))
        self.reset()

    def reset(self) -> None:
        """Before any sound: each tempo equally likely a priori, times a broad preference for
        moderate tempi (dbn.tempo_log_prior), spread evenly over the tempo's positions (uniform
        over states would favour slow tempi, which have more of them)."""
        prior = np.exp(tempo_log_prior(60.0 * self.fps / self.periods)) / self.periods
        self.alpha = prior / prior.sum()
        self._mode: int | None = None

    def step(self, activation: float) -> None:
        """Advance one frame and weigh the states by the frame's beat ``activation``."""
        space, alpha = self.space, self.alpha
        moved = np.empty_like(alpha)
        moved[1:] = alpha[:-1]  # every position advances one frame ...
        moved[space.first] = (alpha[space.last] @ self.transitions) * self.beat_weight  # ... and a finished beat starts the next, maybe at another tempo
        act = min(max(float(activation), TINY), 1.0 - TINY)
        moved *= np.where(space.beat, act, (1.0 - act) / (self.observation_lambda - 1.0))
        total = moved.sum()
        self.alpha = moved / total if total > 0 else np.full_like(moved, 1.0 / moved.size)

    def next_beat(self) -> tuple[float, float, float]:
        """(frames from the current frame to the next beat's peak, the probability that it is
        there to a frame either way (given the tempo), the period in frames), the most probable."""
        horizon = int(self.space.intervals.max()) + 2
        # within the most probable tempo (periods within TEMPO_SPREAD of it), so that a second
        # reading (half or double time) does not make the next beat jump between the two
        by_tempo = self._near_tempo @ np.add.reduceat(self.alpha, self.space.first)
        j = int(np.argmax(by_tempo))
        if self._mode is not None and by_tempo[self._mode] >= MODE_SWITCH * by_tempo[j]:
            j = self._mode  # the reading followed so far stays until another is clearly likelier
        self._mode = j
        best = float(self.space.intervals[j])
        mode = np.abs(self.periods / best - 1.0) <= TEMPO_SPREAD
        alpha = np.where(mode, self.alpha, 0.0)
        mass = np.bincount(self.remaining, weights=alpha, minlength=horizon + 1) / max(float(alpha.sum()), 1e-300)
        frames = int(np.argmax(mass[1:]) + 1)
        near = float(mass[max(1, frames - 1): frames + 2].sum())
        at = (self.remaining == frames) & mode
        weight = max(float(self.alpha[at].sum()), 1e-300)
        period = float(np.sum(alpha * self.periods) / max(float(alpha.sum()), 1e-300))  # between the integer periods
        offset = float(np.sum(self.alpha[at] * self.peak_offset[at]) / weight)
        return frames + offset, near, period


class BarFilter:
    """P(meter, position | bar-line probabilities so far), one beat a step (BarDecoder's model)."""

    def __init__(self, decoder: BarDecoder | None = None) -> None:
        self.decoder = decoder or BarDecoder()
        self.meter, self.position = self.decoder._states()
        self.transitions = np.exp(self.decoder.log_transitions())
        self.prior = np.array([METER_PRIOR.get(int(m), 0.05) / m for m in self.meter])
        self.prior /= self.prior.sum()
        self.reset()

    def reset(self) -> None:
        self.alpha: np.ndarray | None = None  # before the first beat

    def step(self, downbeat: float) -> None:
        """The next beat, with the probability ``downbeat`` that it is a bar line."""
        d = min(max(float(downbeat), 1e-4), 1.0 - 1e-4)
        prior = self.decoder.prior
        emit = np.where(self.position == 0, d / prior, (1.0 - d) / (1.0 - prior)) ** self.decoder.weight
        predicted = self.prior if self.alpha is None else self.alpha @ self.transitions
        alpha = predicted * emit
        self.alpha = alpha / alpha.sum()

    def ahead(self, beats: int) -> tuple[int, int, float]:
        """(bar position, meter, probability of that position) of the beat ``beats`` after the
        last one stepped (0: that beat itself)."""
        alpha = self.prior if self.alpha is None else self.alpha
        for _ in range(beats):
            alpha = alpha @ self.transitions
        meters = {m: float(alpha[self.meter == m].sum()) for m in METERS if m in self.meter}
        meter = max(meters, key=meters.__getitem__)
        in_meter = np.where(self.meter == meter, alpha, 0.0)
        state = int(np.argmax(in_meter))
        return int(self.position[state]), int(meter), float(in_meter[state] / max(in_meter.sum(), 1e-300))

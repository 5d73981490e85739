"""Decoding beats and bars from the network's activations: hidden Markov models in numpy.

**Beats** (the bar-pointer model of Whiteley, Cemgil and Godsill, as Krebs, Böck and Widmer
discretise it, and madmom's DBNBeatTrackingProcessor runs it): the hidden state is a beat
period of tau frames and a position 0..tau-1 within it; the position advances one frame a frame;
at the end of a beat the period may change to tau' with probability proportional to
exp(-lambda |tau'/tau - 1|). The first tau/16 positions of a beat observe the beat activation,
the others its complement. Viterbi gives the path; each beat is the activation peak inside its
stretch of beat positions, placed between frames by a parabola through the peak.

**Bars**: a second model over the beats found: the state is (beats a bar m in METERS, position
0..m-1); the position advances a beat a beat; a bar line (position 0) observes the bar-line
activation at that beat over its prior, the other positions its complement over theirs; at a bar's end the meter may
change (rarely), and a bar may restart early (more rarely still: a beat missed or doubled). So
the meter and the bar phase come out of one decoding, with the meter's evidence weighed over
the whole song.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

METERS = (2, 3, 4, 5, 6, 7)
METER_PRIOR = {2: 0.15, 3: 0.2, 4: 0.4, 5: 0.05, 6: 0.12, 7: 0.08}
TINY = 1e-7
PRIOR_BPM, PRIOR_OCTAVES = 120.0, 1.0  # a broad preference for moderate tempi (log-normal)
TEMPO_PRIOR_WEIGHT = 10.0  # each beat of tempo b weighs p(b)^TEMPO_PRIOR_WEIGHT, offline and live


def tempo_log_prior(bpm: np.ndarray, centre: float = PRIOR_BPM, octaves: float = PRIOR_OCTAVES) -> np.ndarray:
    """log p(tempo), up to a constant: log-normal around ``centre`` BPM, ``octaves`` wide."""
    return -0.5 * (np.log2(bpm / centre) / octaves) ** 2


NumberRule = tuple[tuple[str, ...], Callable[[float], bool], str]  # fields, the range they must be in, the range said


def _check_numbers(owner: object, rules: tuple[NumberRule, ...]) -> None:
    """A ValueError naming the first of ``owner``'s fields that is not a number in its rule's range."""
    for names, inside, expected in rules:
        for name in names:
            value = getattr(owner, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not inside(value):
                raise ValueError(f"{type(owner).__name__} {name}: expected a number x with {expected}, got {value!r}")


@dataclass(frozen=True)
class BeatStateSpace:
    """States grouped by period: period ``intervals[j]`` owns states first[j] .. last[j]."""

    intervals: np.ndarray  # frames a beat, one per tempo
    first: np.ndarray
    last: np.ndarray
    beat: np.ndarray  # bool per state: in the beat's first 1/observation_lambda

    @property
    def n_states(self) -> int:
        return int(self.last[-1] + 1)

    @property
    def beat_positions(self) -> np.ndarray:
        """How many of each period's first positions observe the beat."""
        return np.add.reduceat(self.beat.astype(int), self.first)

    @property
    def position(self) -> np.ndarray:
        return np.concatenate([np.arange(t) for t in self.intervals])

    @property
    def tempo_index(self) -> np.ndarray:
        return np.repeat(np.arange(self.intervals.size), self.intervals)


def beat_state_space(fps: float, min_bpm: float, max_bpm: float, observation_lambda: float) -> BeatStateSpace:
    intervals = np.arange(int(np.floor(60.0 * fps / max_bpm)), int(np.ceil(60.0 * fps / min_bpm)) + 1)
    last = np.cumsum(intervals) - 1
    first = last - intervals + 1
    positions = np.concatenate([np.arange(t) for t in intervals])
    periods = np.repeat(intervals, intervals)
    beat = positions < np.maximum(periods / observation_lambda, 1.0)
    return BeatStateSpace(intervals=intervals, first=first, last=last, beat=beat)


def tempo_transitions(intervals: np.ndarray, transition_lambda: float) -> np.ndarray:
    """log P(period j | period i) at a beat's end, (tempi, tempi): proportional to
    exp(-lambda |log(tau_j / tau_i)|), an L1 distance in log period (madmom's
    exp(-lambda |tau_j / tau_i - 1|) to first order), so that the Viterbi step is a distance
    transform; each row normalised."""
    log_period = np.log(intervals.astype(float))
    log_prob = -transition_lambda * np.abs(log_period[None, :] - log_period[:, None])
    return log_prob - np.log(np.exp(log_prob).sum(axis=1, keepdims=True))


@dataclass
class BeatDecoder:
    """Viterbi decoding of beat frames from a beat activation at ``fps``."""

    fps: float = 50.0
    min_bpm: float = 50.0
    max_bpm: float = 230.0
    # madmom's 100 gives a tempo change too cheaply for a song at a steady tempo: a path slips to the
    # off-beat and back mid-song. 200, on the corpus's validation songs as rendered and with a tempo
    # drift of 3 % over 30 s and of 6 % over 20 s laid over them (bench/eval_beats.py --tempo-drift),
    # gains on beat F, CMLt and AMLt in all three and is even on the bar lines; 450 breaks down.
    transition_lambda: float = 200.0
    observation_lambda: float = 16.0
    threshold: float = 0.15
    # each beat of tempo b adds w log p(b), p log-normal (prior_bpm, prior_octaves): without it a path
    # at 1.5 or 2 times the tempo, collecting every weaker peak between the beats, wins on melodies
    tempo_prior_weight: float = TEMPO_PRIOR_WEIGHT
    prior_bpm: float = PRIOR_BPM
    prior_octaves: float = PRIOR_OCTAVES
    space: BeatStateSpace = field(init=False)
    log_transitions: np.ndarray = field(init=False)
    beat_prior: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        _check_numbers(self, ((("fps", "min_bpm", "max_bpm", "transition_lambda", "observation_lambda", "prior_bpm", "prior_octaves"),
                               lambda x: 0 < x < math.inf, "x > 0"),
                              (("threshold", "tempo_prior_weight"), lambda x: 0 <= x < math.inf, "x >= 0")))
        if self.min_bpm >= self.max_bpm:
            raise ValueError(f"BeatDecoder min_bpm: expected less than max_bpm {self.max_bpm}, got {self.min_bpm}")
        self.space = beat_state_space(self.fps, self.min_bpm, self.max_bpm, self.observation_lambda)
        self.log_transitions = tempo_transitions(self.space.intervals, self.transition_lambda)
        self.beat_prior = self.tempo_prior_weight * tempo_log_prior(60.0 * self.fps / self.space.intervals, self.prior_bpm, self.prior_octaves)

    def viterbi(self, activation: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
        """The most likely path, as (the frame each beat starts, its period index), and its log
        probability per frame.

        Positions only advance, so a beat of period tau started at frame s ends at s + tau - 1
        whatever happens in between, and the score of starting a beat at frame t depends only on
        beats started at t - tau: at least the shortest period earlier. The recursion runs over
        beat starts alone, that many frames at a time in one array step. The off-beat observation
        is the same for every state, so only the beat positions' excess over it enters.
        """
        space = self.space
        act = np.clip(activation.astype(np.float64), TINY, 1.0 - TINY)
        off = np.log((1.0 - act) / (self.observation_lambda - 1.0))
        excess = np.log(act) - off
        tau = space.intervals
        n_beat = space.beat_positions
        frames, tempi, pad = act.size, tau.size, int(tau.max())
        cumulative = np.zeros(pad + frames + pad + 1)  # cumulative[pad + k] = sum of excess[:k]; zero before 0
        cumulative[pad + 1: pad + frames + 1] = np.cumsum(excess)
        cumulative[pad + frames + 1:] = cumulative[pad + frames]

        def excess_sum(start: np.ndarray, stop: np.ndarray) -> np.ndarray:  # sum of excess[start:stop]
            return cumulative[pad + stop] - cumulative[pad + start]

        starts = np.arange(-pad, frames)
        # the rest of a beat started at s (its positions 1 .. n-1 that observe the beat), per period
        rest = excess_sum(starts[None, :] + 1, starts[None, :] + n_beat[:, None])  # (tempi, pad + frames)
        score = np.full((pad + frames, tempi), -np.log(space.n_states))  # a beat started before frame 0: the uniform start
        ended = np.zeros((frames, tempi))  # the score of each period's beat ending just before frame t, normalised
        columns = np.arange(tempi)
        log_period = np.log(tau.astype(float))
        lam = self.transition_lambda
        norm = self.log_transitions[:, 0] + lam * np.abs(log_period[0] - log_period)  # -log of each row's normaliser
        up, down = lam * log_period, -lam * log_period
        block = int(tau.min())
        for t0 in range(0, frames, block):
            ts = np.arange(t0, min(t0 + block, frames))
            source = ts[:, None] - tau[None, :]  # (block, tempi): where the previous beat of each period started
            previous = score[pad + source, columns] + rest[columns, pad + source] + norm
            ended[ts] = previous
            # max over i of previous_i - lam |x_j - x_i|: from below and from above, by running maxima
            below = np.maximum.accumulate(previous + up, axis=1) + down
            above = np.maximum.accumulate((previous + down)[:, ::-1], axis=1)[:, ::-1] + up
            score[pad + ts] = np.maximum(below, above) + excess[ts][:, None] + self.beat_prior[None, :]
        last = frames - 1
        best_value, best_start, best_tempo = -np.inf, 0, 0
        for j in range(tempi):  # the path ends inside a beat of period j started p frames before the end
            s = last - np.arange(tau[j])
            value = score[pad + s, j] + excess_sum(s + 1, s + 1 + np.minimum(np.arange(tau[j]), n_beat[j] - 1))
            k = int(value.argmax())
            if value[k] > best_value:
                best_value, best_start, best_tempo = float(value[k]), int(s[k]), j
        beats, periods = [], []
        start, j = best_start, best_tempo
        while start >= 0:
            beats.append(start)
            periods.append(j)
            previous_tempo = int(np.argmax(ended[start] + self.log_transitions[:, j] - norm))
            start, j = start - int(tau[previous_tempo]), previous_tempo
        return np.asarray(beats[::-1], dtype=int), np.asarray(periods[::-1], dtype=int), \
            (best_value + float(off.sum())) / max(frames, 1)

    def decode(self, activation: np.ndarray) -> np.ndarray:
        """The most likely beat sequence under the tempo model.

        Parameters
        ----------
        activation : np.ndarray
            (frames,) beat probability per frame, at the decoder's ``fps``.

        Returns
        -------
        np.ndarray
            Beat times in frames (fractional: each beat's activation peak, refined), between the first
            and the last frame whose activation reaches ``threshold`` (as madmom does: the model would
            otherwise run on past the music and place beats in the silence). Empty when no frame does.
        """
        loud = np.flatnonzero(activation >= self.threshold)
        if loud.size < 2:
            return np.zeros(0)
        margin = int(self.space.beat_positions.max()) + 2  # a first beat right at the start still starts inside
        first, last = max(int(loud[0]) - margin, 0), min(int(loud[-1]) + margin, activation.size)
        part = activation[first:last]
        starts, periods, _ = self.viterbi(part)
        n_beat = self.space.beat_positions
        beats = []
        for start, j in zip(starts, periods):
            lo, hi = max(start - 1, 0), min(start + n_beat[j] + 1, part.size)
            peak = lo + int(np.argmax(part[lo:hi]))
            beats.append(peak + _parabola(part, peak))
        return np.asarray(beats, dtype=float) + first


def _parabola(y: np.ndarray, i: int) -> float:
    """Offset (frames, within +-0.5) of the vertex of the parabola through y[i-1], y[i], y[i+1]."""
    if i <= 0 or i >= y.size - 1:
        return 0.0
    a, b, c = float(y[i - 1]), float(y[i]), float(y[i + 1])
    denominator = a - 2 * b + c
    return float(np.clip(0.5 * (a - c) / denominator, -0.5, 0.5)) if denominator < 0 else 0.0


@dataclass(frozen=True)
class BarPath:
    positions: np.ndarray  # 0-based position in the bar of every beat (0: a bar line)
    meters: np.ndarray  # beats a bar of the bar each beat is in

    @property
    def beats_per_bar(self) -> int:
        """The meter most of the song's beats are in."""
        values, counts = np.unique(self.meters, return_counts=True)
        return int(values[np.argmax(counts)]) if values.size else 4


@dataclass
class BarDecoder:
    """Viterbi over (meter, position in the bar), one step a beat."""

    meters: tuple[int, ...] = METERS
    meter_change: float = 1e-4  # at a bar's end
    restart: float = 1e-5  # a bar line before the bar is full
    weight: float = 1.0  # the observations' weight against the transitions
    # the share of beats that are bar lines in the network's training data: its bar-line
    # probability is a posterior under that prior, and the model's own transitions bring the
    # prior of each meter, so the observation is the likelihood ratio d / prior
    prior: float = 0.3

    def __post_init__(self) -> None:
        # a transition's probability may be 0 (never); the prior is a share, the weight a scale
        _check_numbers(self, ((("meter_change", "restart"), lambda x: 0 <= x < 1, "0 <= x < 1"),
                              (("prior",), lambda x: 0 < x < 1, "0 < x < 1"),
                              (("weight",), lambda x: 0 < x < math.inf, "x > 0")))
        if not self.meters or any(not isinstance(m, int) or m < 2 for m in self.meters):
            raise ValueError(f"BarDecoder meters: expected beats a bar of 2 or more, got {self.meters!r}")

    def _states(self) -> tuple[np.ndarray, np.ndarray]:
        meter = np.concatenate([np.full(m, m) for m in self.meters])
        position = np.concatenate([np.arange(m) for m in self.meters])
        return meter, position

    def log_transitions(self) -> np.ndarray:
        meter, position = self._states()
        n = meter.size
        prob = np.zeros((n, n))
        bar_starts = np.flatnonzero(position == 0)
        for s in range(n):
            if position[s] == meter[s] - 1:  # the bar is full: a bar line, the same meter or rarely another
                for target in bar_starts:
                    prob[s, target] = 1.0 - self.meter_change if meter[target] == meter[s] else self.meter_change / (len(self.meters) - 1)
            else:
                prob[s, s + 1] = 1.0 - self.restart
                prob[s, s - position[s]] = self.restart
        with np.errstate(divide="ignore"):
            return np.log(prob / prob.sum(axis=1, keepdims=True))

    def decode(self, downbeat: np.ndarray) -> BarPath:
        """The most likely meter and bar position of every beat.

        Parameters
        ----------
        downbeat : np.ndarray
            (beats,) the probability that each beat is a bar line.

        Returns
        -------
        BarPath
            The position of each beat in its bar (0: a bar line) and the meter (beats a bar) most of
            the beats are in.
        """
        meter, position = self._states()
        if downbeat.size == 0:
            return BarPath(np.zeros(0, dtype=int), np.zeros(0, dtype=int))
        d = np.clip(downbeat.astype(np.float64), 1e-4, 1 - 1e-4)
        on, off = np.log(d / self.prior), np.log((1 - d) / (1 - self.prior))
        emit = self.weight * np.where(position[None, :] == 0, on[:, None], off[:, None])
        prior = np.log(np.array([METER_PRIOR.get(int(m), 0.05) / m for m in meter]))
        trans = self.log_transitions()
        delta = prior + emit[0]
        back = np.zeros((d.size, meter.size), dtype=np.int64)
        for k in range(1, d.size):
            candidates = delta[:, None] + trans
            back[k] = candidates.argmax(axis=0)
            delta = candidates[back[k], np.arange(meter.size)] + emit[k]
        state = int(delta.argmax())
        path = np.empty(d.size, dtype=np.int64)
        for k in range(d.size - 1, -1, -1):
            path[k] = state
            state = int(back[k][state])
        return BarPath(positions=position[path], meters=meter[path])

"""Beats and bars of music as it is heard, each next beat published before it sounds.

Blocks of samples go in (``push``); out come BeatPredictions and, at each bar line, the bar
just heard (LiveBar). The causal beat network (models/beat_tcn_causal.npz) reads the streamed
features (stream_features.py); the beat filter (filters.py) runs the offline tracker's tempo
model forward, frame by frame; when the beat it expected has passed, the causal bar network
reads that beat's beat-synchronous features (bar_features.py) and the bar filter steps. Times
are stream seconds: sample n sounds at n / sr.

Publishing: the next beat at least MIN_LEAD after the last sample heard; again when the
prediction moves by more than UPDATE_SECONDS. No beat (``has_beat`` false): fewer than
LOCK_BEATS beats found yet, or the network's evidence at the last beats below MIN_STRENGTH, or
their steadiness (periodicity less JITTER_WEIGHT x jitter, beats.regularity) below
MIN_STEADINESS (speech, applause, noise), with hysteresis once locked (HOLD); or silence for
SILENCE_SECONDS, which also resets both filters and the beat history so the music that
follows is tracked afresh. Before the lock, the beats found at another tempo reading (an
interval more than TEMPO_JUMP off the period followed now) are forgotten.

Look-back: at each beat passed, the offline wide beat network (the two-sided one that finds the
file analysis's beats) reads the last LOOKBACK_SECONDS of features, and the beat filter is run again over
that window, from its own state LOOKBACK_CONTEXT into it (kept every SNAPSHOT_FRAMES), on the
mean of the offline and the causal evidence (CAUSAL_SHARE); it goes on from the state this
gives. Hearing what follows a beat as well as what precedes it, the offline network puts a
melody's beats on the beat where the causal one often hears the off-beat; the causal share
keeps the songs the offline network gets wrong in a short window.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from music_analyzer.bar_features import bar_features, bar_layout
from music_analyzer.beat_features import FPS, N_FEATURES, SR
from music_analyzer.beat_network import StreamingNetwork, load_network
from music_analyzer.beats import beat_evidence, regularity
from music_analyzer.features import frame_features, segment_energy, segment_features
from music_analyzer.live.filters import BarFilter, BeatFilter
from music_analyzer.live.stream_features import StreamingBeatFeatures

MIN_LEAD = 0.12  # s
UPDATE_SECONDS = 0.015
PASS_DELAY = 0.04  # s after an expected beat, its evidence (two frames either side) is all in
LOCK_BEATS = 3
TEMPO_JUMP = 0.25  # a beat interval this far off the period followed was found at another reading of the tempo
STRENGTH_BEATS = 8
MIN_STRENGTH = 0.2
MIN_STEADINESS = 0.1  # periodicity - JITTER_WEIGHT x jitter (beats.regularity) of the last HISTORY_SECONDS
JITTER_WEIGHT = 2.0
HOLD, HOLD_STEADINESS = 0.5, 0.2  # once locked: strength down to half its threshold, steadiness 0.2 under its own
SILENCE_DB = -60.0
SILENCE_SECONDS = 0.5
SILENT_FRAMES = int(SILENCE_SECONDS * FPS)
HISTORY_SECONDS = 6.0  # of frames kept for the bar features (three beats at the slowest tempo)
AUDIO_SECONDS = 12.0  # of samples kept for the bar summaries (a bar at the slowest tempo, twice)
LOOKBACK_SECONDS = 8.0  # of frames the offline network re-reads at each beat passed
LOOKBACK_CONTEXT = 1.0  # s of the window before the state it re-filters from: the offline network's context
MIN_LOOKBACK_SECONDS = 2.0
SNAPSHOT_FRAMES = 25  # the beat filter's state is kept this often, for the look-back to start from
CAUSAL_SHARE = 0.5  # of the causal network's evidence in the look-back's


@dataclass(frozen=True)
class BeatPrediction:
    time: float  # s (stream time) the beat will sound
    index: int  # beats since the stream started; an update of a prediction keeps its index
    bar_position: int  # 0: a bar line
    beats_per_bar: int
    tempo_bpm: float
    confidence: float  # 0..1: the tempo model's probability of the beat at that time, to a frame
    has_beat: bool
    issued: float  # s (stream time) of the last sample heard when it was made


@dataclass(frozen=True)
class LiveBar:
    start: float  # s, its bar line
    end: float  # s, the next bar line
    beats: int
    tempo_bpm: float
    features: np.ndarray  # (30,) in FEATURE_NAMES order, as the offline segments'
    loudness_db: float
    onsets_per_second: float


def no_beat(last: BeatPrediction | None, now: float) -> BeatPrediction:
    """The prediction that the beat is gone (the input stopped or the tracking failed), at
    ``now``, numbered after ``last`` and keeping its meter and tempo."""
    return BeatPrediction(time=now, index=(last.index + 1) if last else 0, bar_position=0,
                          beats_per_bar=last.beats_per_bar if last else 4,
                          tempo_bpm=last.tempo_bpm if last else 100.0, confidence=0.0, has_beat=False, issued=now)


@dataclass
class StreamClock:
    """A stream's time base on a clock: each block's capture stamp less the samples heard
    before it is the clock's time of the stream's sample 0, so stream times (the tracker's)
    become clock times by adding it."""

    sr: int = SR
    heard: int = 0  # samples

    def start_of(self, samples: int, stamp: float) -> float:
        """The clock's time of sample 0 by a block of ``samples`` captured at ``stamp``, the
        block after those heard so far."""
        start = stamp - self.heard / self.sr
        self.heard += samples
        return start


class OnlineBeatTracker:
    """Causal beat, bar and bar-feature tracking of one stream of mono audio at SR; ``look_back``
    false leaves out the look-back (the causal network and the forward filter alone)."""

    def __init__(self, sr: int = SR, look_back: bool = True) -> None:
        self.sr = sr
        self.features = StreamingBeatFeatures(sr)
        self.beat_network = StreamingNetwork(load_network("beat", causal=True))
        self.bar_network = StreamingNetwork(load_network("bar", causal=True))
        self._bar_layout = bar_layout(self.bar_network.inputs)
        self.beat_filter = BeatFilter(fps=FPS)
        self.bar_filter = BarFilter()
        self.lookback_network = load_network("wide_beat") if look_back else None
        self._lookback_filter = BeatFilter(fps=FPS)
        self._heard_from = 0  # the first frame after the last silence
        self._snapshots: deque[tuple[int, np.ndarray]] = deque(maxlen=int(LOOKBACK_SECONDS * FPS / SNAPSHOT_FRAMES) + 2)
        keep = int(max(HISTORY_SECONDS, LOOKBACK_SECONDS) * FPS)
        self._values = np.zeros((N_FEATURES, 0), dtype=np.float32)
        self._evidence = np.zeros((2, 0), dtype=np.float32)
        self._first_frame = 0  # the frame of _values[:, 0]
        self._keep = keep
        self._audio: deque[np.ndarray] = deque()
        self._audio_start = 0  # the sample of the first kept block
        self._audio_kept = 0
        self.beats: list[float] = []  # beat times found (s), the last HISTORY_SECONDS of them
        self.beat_count = 0
        self.bar_positions: deque[int] = deque(maxlen=16)
        self._stepped = -1  # the number of the last beat the bar filter has read (-1: none yet)
        self._expected: float | None = None
        self._period = 0.5
        self._strength: deque[float] = deque(maxlen=STRENGTH_BEATS)
        self.periodicity, self.jitter = 0.0, 1.0
        self._locked = False
        self._quiet_frames = 0
        self._last_bar_line: float | None = None
        self.published: BeatPrediction | None = None

    @property
    def now(self) -> float:
        """Stream time of the last sample heard."""
        return self.features.samples_seen / self.sr

    @property
    def strength(self) -> float:
        return float(np.median(self._strength)) if self._strength else 0.0

    @property
    def steadiness(self) -> float:
        return self.periodicity - JITTER_WEIGHT * self.jitter

    @property
    def has_beat(self) -> bool:
        """Locked: LOCK_BEATS beats found with strength and steadiness over their thresholds; once
        locked, until silence or until they fall a margin (HOLD) under them, so that one weak bar
        does not send the robot to rest."""
        return self._locked

    def _update_lock(self) -> None:
        """The lock from what changes it (a silent frame, a beat passed); idempotent."""
        if self._quiet_frames >= SILENT_FRAMES or len(self._strength) < LOCK_BEATS:
            self._locked = False
        elif self._locked:
            self._locked = self.strength >= HOLD * MIN_STRENGTH and self.steadiness >= MIN_STEADINESS - HOLD_STEADINESS
        else:
            self._locked = self.strength >= MIN_STRENGTH and self.steadiness >= MIN_STEADINESS

    def push(self, block: np.ndarray) -> list[BeatPrediction | LiveBar]:
        """Hear ``block`` (mono samples at SR); the predictions and bars it gives."""
        block = np.asarray(block, dtype=np.float32).reshape(-1)
        self._keep_audio(block)
        values, level_db, first = self.features.push(block)
        if values.shape[1] == 0:
            return []
        activations = self.beat_network.push(values)
        self._values = np.concatenate([self._values, values], axis=1)
        self._evidence = np.concatenate([self._evidence, activations], axis=1)
        drop = self._values.shape[1] - self._keep
        if drop > 0:
            self._values, self._evidence = self._values[:, drop:], self._evidence[:, drop:]
            self._first_frame += drop
        evidence = beat_evidence(activations)
        events: list[BeatPrediction | LiveBar] = []
        for k in range(values.shape[1]):
            frame = first + k
            self._quiet_frames = self._quiet_frames + 1 if level_db[k] < SILENCE_DB else 0
            if self._quiet_frames == SILENT_FRAMES:
                self._restart()
            if self._quiet_frames >= SILENT_FRAMES:
                self._heard_from = frame + 1
            self._update_lock()
            if self._quiet_frames < SILENT_FRAMES:
                self.beat_filter.step(float(evidence[k]))
                if frame % SNAPSHOT_FRAMES == 0:
                    self._snapshots.append((frame, self.beat_filter.alpha.copy()))
            # else the filter waits at its prior: stepped through silence, it would drift to the slowest
            # tempi (their states go longest without a beat) and hear the music that follows at half time
            events += self._on_frame(frame)
        return events

    def _restart(self) -> None:
        self.beat_filter.reset()
        self.bar_filter.reset()
        self._snapshots.clear()
        self._strength.clear()
        self.beats = []  # the music before the silence says nothing of the music after it
        self.periodicity, self.jitter = 0.0, 1.0
        self._locked = False
        self._expected = None
        self._last_bar_line = None

    def _forget_other_tempo(self) -> None:
        """Forget the beats up to the last interval more than TEMPO_JUMP off the period followed
        now: found while the filter heard another tempo, they say nothing of this one's steadiness."""
        intervals = np.diff(self.beats)
        off = np.flatnonzero(np.abs(intervals / self._period - 1.0) > TEMPO_JUMP)
        if off.size:
            drop = int(off[-1]) + 1
            self.beats = self.beats[drop:]
            for _ in range(min(drop, len(self._strength) - 1)):
                self._strength.popleft()

    def _on_frame(self, frame: int) -> list[BeatPrediction | LiveBar]:
        ahead, confidence, period_frames = self.beat_filter.next_beat()
        upcoming = (frame + ahead) / FPS
        events: list[BeatPrediction | LiveBar] = []
        if self._expected is not None and frame / FPS >= self._expected + PASS_DELAY:
            events += self._beat_passed(self._expected, frame)  # its evidence is all in
            self._expected = None
        if self._expected is None or abs(upcoming - self._expected) < 0.5 * self._period:
            self._expected = upcoming  # the next beat, or a revision of it (a jump is not: that beat still comes)
        self._period = period_frames / FPS
        target, later = upcoming, 0
        while target < self.now + MIN_LEAD:
            target, later = target + self._period, later + 1
        last = self.published
        if last is not None and abs(target - last.time) < UPDATE_SECONDS and last.has_beat == self.has_beat:
            return events
        # the beat expected next (not yet passed) is beat number beat_count; the target is whole periods after it
        ahead_of_expected = round((target - self._expected) / self._period) if self._expected is not None else later
        index = self.beat_count + max(int(ahead_of_expected), 0)
        if last is not None and index <= last.index and abs(target - last.time) > 0.5 * self._period:
            index = last.index + 1
        position, meter, _ = self.bar_filter.ahead(max(index - self._stepped, 0))
        self.published = BeatPrediction(time=target, index=index, bar_position=position, beats_per_bar=meter,
                                        tempo_bpm=60.0 / self._period, confidence=confidence, has_beat=self.has_beat,
                                        issued=self.now)
        return [*events, self.published]

    def _beat_passed(self, expected: float, frame: int) -> list[BeatPrediction | LiveBar]:
        """The beat expected at ``expected`` s has passed (the filter now expects the next)."""
        centre = int(round(expected * FPS))
        lo = max(centre - 2, self._first_frame)
        hi = min(centre + 3, frame + 1, self._first_frame + self._values.shape[1])
        if hi <= lo:
            return []
        evidence = self._evidence[:, lo - self._first_frame: hi - self._first_frame].max(axis=0)
        k = int(np.argmax(evidence))
        shift = 0.0
        if 0 < k < evidence.size - 1:  # the peak between frames, by a parabola through it
            a, b, c = (float(v) for v in evidence[k - 1: k + 2])
            curvature = a - 2 * b + c
            shift = float(np.clip(0.5 * (a - c) / curvature, -0.5, 0.5)) if curvature < 0 else 0.0
        peak = lo + k + shift
        self._strength.append(float(evidence.max()))
        self.beats.append(peak / FPS)
        self.beats = [b for b in self.beats if b > peak / FPS - HISTORY_SECONDS]
        if not self._locked:
            self._forget_other_tempo()
        self.periodicity, self.jitter = regularity(self._evidence[0], np.array(self.beats), FPS)
        self.beat_count += 1
        self._update_lock()
        self._look_back(frame)
        return self._step_bars()

    def _look_back(self, frame: int) -> None:
        """Re-filter the last LOOKBACK_SECONDS, up to ``frame``, on evidence that is partly the
        offline network's, from the beat filter's own state at the window's start, and go on from
        the state that gives."""
        if self.lookback_network is None:
            return
        start = max(self._first_frame, self._heard_from, frame + 1 - int(LOOKBACK_SECONDS * FPS))
        if frame + 1 - start < MIN_LOOKBACK_SECONDS * FPS:
            return
        snapshot = next(((f, a) for f, a in self._snapshots if start + LOOKBACK_CONTEXT * FPS <= f < frame), None)
        if snapshot is None:
            return
        origin, alpha = snapshot
        window = slice(start - self._first_frame, frame + 1 - self._first_frame)
        offline = beat_evidence(self.lookback_network.activations(self._values[:, window]))
        evidence = (1.0 - CAUSAL_SHARE) * offline + CAUSAL_SHARE * beat_evidence(self._evidence[:, window])
        self._lookback_filter.alpha = alpha.copy()
        for value in evidence[origin + 1 - start:]:
            self._lookback_filter.step(float(value))
        self.beat_filter.alpha = self._lookback_filter.alpha.copy()

    def _step_bars(self) -> list[BeatPrediction | LiveBar]:
        """The bar filter reads the beat before the last one found (its span is now complete)."""
        if len(self.beats) < 2:
            return []
        frames = np.array(self.beats[-3:]) * FPS - self._first_frame
        if frames[0] < 0:
            frames = frames[1:]
        column = frames.size - 2  # the beat whose span ends at the last beat found
        features = bar_features(self._values, self._evidence[0], self._evidence[1], frames,
                                self._bar_layout)[:, column: column + 1]
        downbeat = float(self.bar_network.push(features)[0, 0])
        self.bar_filter.step(downbeat)
        self._stepped = self.beat_count - 2  # the number of the beat it read, beats[-2] (the last found is beat_count - 1)
        position, _, _ = self.bar_filter.ahead(0)
        self.bar_positions.append(position)
        beat_time = self.beats[-2]
        if position != 0:
            return []
        bar, self._last_bar_line = self._last_bar_line, beat_time
        if bar is None or not self.has_beat:
            return []
        return [self._summary(bar, beat_time)]

    def _keep_audio(self, block: np.ndarray) -> None:
        self._audio.append(block)
        self._audio_kept += block.size
        while self._audio and self._audio_kept - self._audio[0].size > AUDIO_SECONDS * self.sr:
            old = self._audio.popleft()
            self._audio_kept -= old.size
            self._audio_start += old.size

    def _summary(self, start: float, end: float) -> LiveBar:
        """The bar from ``start`` to ``end`` s, summarised as the offline segments are."""
        samples = np.concatenate(self._audio)
        a = max(0, int(start * self.sr) - self._audio_start)
        b = max(a + 1, int(end * self.sr) - self._audio_start)
        y = samples[a:b]
        frames = frame_features(y, self.sr)
        span = [(0.0, y.size / self.sr)]
        features = segment_features(frames, span)[0]
        loudness, activity = segment_energy(frames, span)
        beats = int(sum(1 for t in self.beats if start - 1e-6 <= t < end - 1e-6)) or 1
        return LiveBar(start=start, end=end, beats=beats, tempo_bpm=60.0 * beats / max(end - start, 1e-3),
                       features=np.nan_to_num(features), loudness_db=float(loudness[0]), onsets_per_second=float(activity[0]))


def final_predictions(predictions: list[BeatPrediction], merge: float = 0.1) -> list[BeatPrediction]:
    """The last prediction of each beat: an update (same index) replaces the earlier ones, and of
    two beats predicted within ``merge`` s of each other (a re-numbered beat) the later-issued
    stands. In time order."""
    last: dict[int, BeatPrediction] = {}
    for p in predictions:
        last[p.index] = p
    out: list[BeatPrediction] = []
    for p in sorted(last.values(), key=lambda b: b.time):
        if out and p.time - out[-1].time < merge:
            if p.issued >= out[-1].issued:
                out[-1] = p
            continue
        out.append(p)
    return out

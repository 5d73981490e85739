"""The online tracker on rendered corpus songs (development part): it locks in, predicts each
beat ahead of time, summarises bars, and says there is no beat in silence and noise."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from music_analyzer.audio import load_audio
from music_analyzer.beat_features import SR
from music_analyzer.corpus.build import make, plan
from music_analyzer.corpus.truth import Truth
from music_analyzer.live.tracker import (
    MIN_LEAD,
    BeatPrediction,
    LiveBar,
    OnlineBeatTracker,
    StreamClock,
    final_predictions,
    no_beat,
)

BLOCK = 1024


def _hear(y: np.ndarray) -> tuple[list[BeatPrediction], list[LiveBar]]:
    tracker = OnlineBeatTracker()
    predictions: list[BeatPrediction] = []
    bars: list[LiveBar] = []
    for i in range(0, y.size, BLOCK):
        for event in tracker.push(y[i:i + BLOCK]):
            (bars if isinstance(event, LiveBar) else predictions).append(event)  # type: ignore[arg-type]
    return predictions, bars


def _final(predictions: list[BeatPrediction]) -> np.ndarray:
    return np.array([p.time for p in final_predictions(predictions) if p.has_beat])


@pytest.fixture(scope="module")
def song(tmp_path_factory: pytest.TempPathFactory) -> tuple[np.ndarray, Truth]:
    folder = tmp_path_factory.mktemp("corpus")
    item = next(i for i in plan("dev", fast_only=True) if i.source == "mma" and i.meter == "4/4" and i.synth == "fluidr3")
    built = make(item, folder)
    truth = Truth.from_dict(json.loads((folder / built.truth).read_text()))
    y = load_audio(Path(folder / built.audio), sr=SR)
    return y[: int(40 * SR)], truth


def test_it_locks_in_and_predicts_every_beat_ahead(song: tuple[np.ndarray, Truth]) -> None:
    import mir_eval

    y, truth = song
    predictions, bars = _hear(y)
    beats = [p for p in predictions if p.has_beat]
    assert beats, "a steady 4/4 song has a beat"
    leads = np.array([p.time - p.issued for p in beats])
    assert leads.min() >= MIN_LEAD - 1e-6, "each prediction is made at least MIN_LEAD s before its beat"
    predicted = _final(predictions)
    true = truth.beats[truth.beats < y.size / SR - 1.0]
    near = [t for t in predicted if np.min(np.abs(true - t)) <= 0.05]
    assert near and near[0] <= 8.0, f"locked in by 8 s, got {near[:1]}"
    after = predicted[predicted >= near[0]]
    f = mir_eval.beat.f_measure(true[true >= near[0]], after, f_measure_threshold=0.07)
    assert f >= 0.8, f"beat F after lock-in {f:.2f}"
    assert len(bars) >= 5 and all(b.features.shape == (30,) and np.isfinite(b.features).all() for b in bars)
    settled = bars[len(bars) // 2:]  # the first bars may be heard at half tempo while the filter settles
    assert all(abs(b.tempo_bpm - 60 / np.median(np.diff(true))) < 0.15 * b.tempo_bpm for b in settled)


def test_the_predicted_bar_lines_and_the_bars_start_on_the_true_bar_lines(song: tuple[np.ndarray, Truth]) -> None:
    """Once settled, a predicted beat's bar position and a bar's start are the true ones: the live
    dance starts its bars there."""
    import mir_eval

    y, truth = song
    predictions, bars = _hear(y)
    half, end = y.size / SR / 2, y.size / SR - 1.0
    lines = np.array([p.time for p in final_predictions(predictions) if p.has_beat and p.bar_position == 0 and half < p.time < end])
    true = truth.downbeats[(truth.downbeats > half) & (truth.downbeats < end)]
    f = mir_eval.beat.f_measure(true, lines)
    assert f >= 0.8, f"predicted bar lines {lines.round(2).tolist()} against the true {true.round(2).tolist()}: F {f:.2f}"
    starts = np.array([b.start for b in bars if half < b.start < end])
    assert starts.size >= 3 and np.all(np.min(np.abs(starts[:, None] - truth.downbeats[None, :]), axis=1) <= 0.07), starts


@pytest.mark.parametrize("song_id", ["folk-ryansMammoth-MorningfairHornpipe", "folk-ryansMammoth-ExilesLamentJig"])
def test_it_finds_the_beat_of_a_melody_without_drums(song_id: str, tmp_path: Path) -> None:
    """Tunes played on one instrument (development part). The hornpipe: the causal network alone
    follows it on the wrong beat after a long search (F 0.61 after a lock-in at 12.8 s); the
    look-back through the offline wide beat network finds it. The 6/8 jig, every eighth note sounding:
    without the beat filter's tempo prior it is followed every two eighths (F 0.43)."""
    import mir_eval

    item = next(i for i in plan("dev", fast_only=False) if i.id == song_id)
    built = make(item, tmp_path)
    truth = Truth.from_dict(json.loads((tmp_path / built.truth).read_text()))
    y = load_audio(Path(tmp_path / built.audio), sr=SR)
    predicted = _final(_hear(y)[0])
    true = truth.beats[truth.beats < y.size / SR - 1.0]
    near = [t for t in predicted if np.min(np.abs(true - t)) <= 0.05]
    assert near and near[0] <= 8.0, f"locked in by 8 s, got {near[:1]}"
    f = mir_eval.beat.f_measure(true[true >= near[0] - 0.05], predicted[predicted >= near[0] - 0.05])
    assert f >= 0.85, f"beat F after lock-in {f:.2f}"


def test_silence_after_music_ends_the_beat_within_a_second(song: tuple[np.ndarray, Truth]) -> None:
    y, _ = song
    music = y[: int(20 * SR)]
    predictions, _ = _hear(np.concatenate([music, np.zeros(int(6 * SR), dtype=np.float32)]))
    end = music.size / SR
    after = [p for p in predictions if p.issued >= end + 1.0]
    assert any(p.has_beat for p in predictions if p.issued < end)
    assert after and not any(p.has_beat for p in after)


def test_noise_has_no_beat() -> None:
    rng = np.random.default_rng(1)
    predictions, bars = _hear((0.1 * rng.standard_normal(int(15 * SR))).astype(np.float32))
    assert not any(p.has_beat for p in predictions) and not bars


def test_it_locks_in_again_within_five_seconds_of_music_after_a_break(song: tuple[np.ndarray, Truth]) -> None:
    import mir_eval

    y, truth = song
    first, second = y[: int(15 * SR)], y[int(15 * SR): int(35 * SR)]
    restart = (first.size + 6 * SR) / SR
    predictions, _ = _hear(np.concatenate([first, np.zeros(6 * SR, dtype=np.float32), second]))
    predicted = _final(predictions)
    true = truth.beats[(truth.beats >= 15.0) & (truth.beats < 34.0)] - 15.0 + restart
    near = [t for t in predicted if t >= restart and np.min(np.abs(true - t)) <= 0.05]
    assert near and near[0] - restart <= 5.0, f"locked in again {near[0] - restart if near else None} s after the restart"
    after = predicted[predicted >= near[0]]
    assert mir_eval.beat.f_measure(true[true >= near[0]], after, f_measure_threshold=0.07) >= 0.8


def test_the_stream_clock_is_the_capture_time_of_sample_zero_by_every_block() -> None:
    clock = StreamClock(sr=1000)
    assert clock.start_of(100, 5.0) == 5.0
    assert clock.start_of(100, 5.102) == pytest.approx(5.002)  # a block captured 2 ms late says so
    assert clock.start_of(50, 5.2) == pytest.approx(5.0)
    assert clock.heard == 250


def test_the_no_beat_prediction_follows_the_last_beat_and_keeps_its_meter() -> None:
    last = BeatPrediction(time=1.0, index=7, bar_position=2, beats_per_bar=3, tempo_bpm=90.0, confidence=0.8,
                          has_beat=True, issued=0.8)
    lost = no_beat(last, 2.5)
    assert (lost.has_beat, lost.index, lost.beats_per_bar, lost.tempo_bpm, lost.time) == (False, 8, 3, 90.0, 2.5)
    assert lost.confidence == 0.0 and no_beat(None, 1.0).index == 0

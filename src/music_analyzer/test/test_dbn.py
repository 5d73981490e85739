"""The beat and bar decoders on activations whose answer is known."""

from __future__ import annotations

import re

import numpy as np
import pytest

from music_analyzer.dbn import BarDecoder, BeatDecoder

FPS = 50.0


def _activation(beat_times: np.ndarray, frames: int, rng: np.random.Generator, noise: float = 0.05) -> np.ndarray:
    act = rng.uniform(0.0, noise, frames)
    for t in beat_times:
        i = t * FPS
        lo = int(np.floor(i))
        for k, w in ((lo, 1 - (i - lo)), (lo + 1, i - lo)):
            if 0 <= k < frames:
                act[k] = max(act[k], 0.9 * w + 0.05)
    return act


def test_beats_of_a_steady_activation_are_found_between_frames() -> None:
    rng = np.random.default_rng(0)
    truth = 0.37 + np.arange(40) * 60.0 / 123.0
    act = _activation(truth, int(truth[-1] * FPS) + 30, rng)
    beats = BeatDecoder(fps=FPS).decode(act) / FPS
    assert beats.size == truth.size
    assert np.max(np.abs(beats - truth)) < 0.012, "within about half a frame"


def test_a_tempo_ramp_is_followed_and_missing_activations_are_bridged() -> None:
    rng = np.random.default_rng(1)
    periods = 60.0 / np.linspace(96.0, 132.0, 80)
    truth = 1.0 + np.r_[0.0, np.cumsum(periods[:-1])]
    act = _activation(np.delete(truth, [20, 21, 50]), int(truth[-1] * FPS) + 30, rng)  # three beats unheard
    beats = BeatDecoder(fps=FPS).decode(act) / FPS
    nearest = np.min(np.abs(beats[:, None] - truth[None, :]), axis=1)
    heard = np.ones(truth.size, dtype=bool)
    heard[[20, 21, 50]] = False
    assert beats.size == truth.size
    assert np.all(nearest[heard] < 0.01) and np.all(nearest[~heard] < 0.06), "unheard beats bridged at the tempo"


def test_off_beat_noise_does_not_move_the_beat() -> None:
    rng = np.random.default_rng(2)
    truth = 0.5 + np.arange(50) * 0.5
    act = _activation(truth, int(truth[-1] * FPS) + 30, rng)
    act += 0.3 * _activation(truth[:-1] + 0.25, act.size, rng)  # weaker off-beats
    beats = BeatDecoder(fps=FPS).decode(act) / FPS
    assert np.median(np.abs(beats - truth[: beats.size])) < 0.01


@pytest.mark.parametrize("meter", [2, 3, 4, 5, 6, 7])
def test_bar_decoder_finds_meter_and_phase(meter: int) -> None:
    rng = np.random.default_rng(meter)
    beats = 60
    phase = 1
    d = rng.uniform(0.02, 0.25, beats)
    d[phase::meter] = rng.uniform(0.55, 0.95, d[phase::meter].size)
    path = BarDecoder().decode(d)
    assert path.beats_per_bar == meter
    assert np.array_equal(np.flatnonzero(path.positions == 0), np.arange(phase, beats, meter))


def test_bar_decoder_follows_a_meter_change() -> None:
    d = np.full(72, 0.05)
    d[0:36:4] = 0.9  # nine bars of four
    d[36::3] = 0.9  # then twelve of three
    path = BarDecoder().decode(d)
    assert set(path.meters[:32]) == {4} and set(path.meters[40:]) == {3}


@pytest.mark.parametrize(("setting", "expected"), [({"weight": 0.0}, "weight: expected a number x with x > 0"),
                                                   ({"prior": 1.0}, "prior: expected a number x with 0 < x < 1"),
                                                   ({"restart": -1e-5}, "restart: expected a number x with 0 <= x < 1"),
                                                   ({"meter_change": float("nan")}, "meter_change: expected a number x with 0 <= x < 1"),
                                                   ({"meters": (1, 4)}, "meters: expected beats a bar of 2 or more")])
def test_bar_decoder_names_a_setting_out_of_range(setting: dict, expected: str) -> None:
    with pytest.raises(ValueError, match=re.escape(f"BarDecoder {expected}")):
        BarDecoder(**setting)


def test_bar_decoder_never_changing_meter_keeps_one() -> None:
    d = np.full(72, 0.05)
    d[0:36:4] = 0.9
    d[36::3] = 0.9
    path = BarDecoder(meter_change=0.0, restart=0.0).decode(d)
    assert set(path.meters) == {path.beats_per_bar}


@pytest.mark.parametrize(("setting", "expected"), [({"prior_octaves": 0.0}, "prior_octaves: expected a number x with x > 0"),
                                                   ({"tempo_prior_weight": -1.0}, "tempo_prior_weight: expected a number x with x >= 0"),
                                                   ({"min_bpm": 300.0}, "min_bpm: expected less than max_bpm 230.0")])
def test_beat_decoder_names_a_setting_out_of_range(setting: dict, expected: str) -> None:
    with pytest.raises(ValueError, match=re.escape(f"BeatDecoder {expected}")):
        BeatDecoder(fps=FPS, **setting)


def test_beat_decoder_tempo_prior_centre_moves_an_ambiguous_level() -> None:
    """Peaks every 0.25 s, every other one as strong: 240 or 120 BPM; the prior's centre decides."""
    frames = 1500
    act = np.full(frames, 0.02)
    act[::int(0.25 * FPS)] = 0.6
    act[::int(0.5 * FPS)] = 0.9
    slow = np.median(np.diff(BeatDecoder(fps=FPS, prior_bpm=100.0, max_bpm=260.0).decode(act))) / FPS
    fast = np.median(np.diff(BeatDecoder(fps=FPS, prior_bpm=240.0, max_bpm=260.0).decode(act))) / FPS
    assert abs(slow - 0.5) < 0.02 and abs(fast - 0.25) < 0.02, (slow, fast)

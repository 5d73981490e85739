"""What went wrong with a song's beats and bar lines, told from the truth (corpus.score.error_kind)."""

from __future__ import annotations

import numpy as np
import pytest

from music_analyzer.corpus.score import ERROR_KINDS, error_kind
from music_analyzer.corpus.truth import Truth

PERIOD = 0.5
BEATS = np.arange(1.0, 61.0, PERIOD)  # 120 BPM for a minute
TRUTH = Truth(beats=BEATS, downbeats=BEATS[::4], beats_per_bar=4)


def _kind(beats: np.ndarray, downbeats: np.ndarray | None = None, beats_per_bar: int = 4) -> str:
    kind = error_kind(TRUTH, beats, beats[::4] if downbeats is None else downbeats, beats_per_bar)
    assert kind in ERROR_KINDS
    return kind


def test_the_truth_itself_is_right_and_a_little_jitter_does_not_change_that() -> None:
    rng = np.random.default_rng(0)
    assert _kind(BEATS) == "right"
    jittered = BEATS + rng.uniform(-0.03, 0.03, BEATS.size)
    assert _kind(jittered, jittered[::4]) == "right"


def test_the_beat_level_comes_first() -> None:
    assert _kind(np.arange(1.0, 61.0, PERIOD / 2)) == "double tempo"
    assert _kind(BEATS[::2]) == "half tempo"
    assert _kind(np.arange(1.0, 61.0, PERIOD * 2 / 3)) == "other tempo", "three beats to the truth's two"


def test_beats_at_the_right_tempo_halfway_between_the_true_ones_are_off_beat() -> None:
    assert _kind(BEATS + PERIOD / 2) == "off-beat"
    assert _kind(BEATS + PERIOD / 4) == "beats astray"
    slipped = np.where(BEATS < 30.0, BEATS, BEATS + PERIOD / 2)  # on the beat, then off it halfway through
    assert _kind(slipped) == "beats astray"


def test_with_the_beats_right_the_meter_and_then_the_bar_phase() -> None:
    assert _kind(BEATS, BEATS[::3], beats_per_bar=3) == "meter"
    assert _kind(BEATS, BEATS[2::4]) == "bar phase flipped", "every bar line on the third beat"
    half = np.concatenate([BEATS[BEATS < 30.0][::4], BEATS[BEATS >= 30.0][1::4]])
    assert _kind(BEATS, half) == "bar phase partly"


def test_beats_beyond_the_truth_do_not_count_and_a_truth_without_beats_is_refused() -> None:
    late = Truth(beats=BEATS[BEATS >= 20.0], downbeats=BEATS[BEATS >= 20.0][::4], beats_per_bar=4)
    intro = np.arange(0.13, 19.9, PERIOD)  # beats heard before the truth's first, at another phase
    beats = np.concatenate([intro, late.beats])
    assert error_kind(late, beats, np.concatenate([intro[::4], late.downbeats]), 4) == "right"
    with pytest.raises(ValueError, match="two beats or more"):
        error_kind(Truth(beats=np.zeros(0), downbeats=np.zeros(0)), BEATS, BEATS[::4], 4)

"""The measures of a dance against the true beats: bas and the hit rate ask of every music beat
whether the motion stops there; the precision asks of every stop whether it is on a beat."""

from __future__ import annotations

import numpy as np
import pytest

from dance.report import HIT_WINDOW, against_reference

PERIOD = 0.5
TRUTH = np.arange(0.0, 30.0, PERIOD)


def test_stops_on_every_beat_score_full_marks_and_a_low_chance_level() -> None:
    measured = TRUTH + 0.01
    truth = against_reference(TRUTH, 0.0, 30.0, measured)
    assert truth["bas"] > 0.95 and truth["hit_rate"] == 1.0
    assert truth["precision"] == 1.0 and truth["density"] == pytest.approx(1.0)
    # a motion shifted by a random fraction of a beat meets a beat's window 2 * HIT_WINDOW of the time
    assert truth["precision_chance"] == pytest.approx(2 * HIT_WINDOW / PERIOD, abs=0.08)


def test_a_stop_between_every_two_beats_halves_the_precision_and_not_the_recall() -> None:
    halves = np.sort(np.r_[TRUTH, TRUTH + PERIOD / 2])
    denser = against_reference(TRUTH, 0.0, 30.0, halves)
    assert denser["hit_rate"] == 1.0 and denser["bas"] > 0.95
    assert denser["precision"] == pytest.approx(0.5, abs=0.02) and denser["density"] == pytest.approx(2.0, abs=0.05)


def test_stops_off_the_beat_lose_precision_and_recall_together() -> None:
    off = against_reference(TRUTH, 0.0, 30.0, TRUTH + PERIOD / 2)
    assert off["precision"] == 0.0 and off["hit_rate"] == 0.0
    assert off["precision_chance"] > off["precision"]


def test_only_the_motion_beats_of_the_danced_span_count() -> None:
    measured = np.r_[TRUTH[(TRUTH >= 10.0) & (TRUTH < 20.0)], np.arange(0.13, 10.0, 0.37)]
    truth = against_reference(TRUTH, 10.0, 20.0, measured)
    assert truth["motion_beats"] == 20 and truth["precision"] == 1.0


def test_no_motion_beats_is_no_precision() -> None:
    truth = against_reference(TRUTH, 0.0, 30.0, np.zeros(0))
    assert truth["motion_beats"] == 0 and truth["precision"] == 0.0 and truth["density"] == 0.0

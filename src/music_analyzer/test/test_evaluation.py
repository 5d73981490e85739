"""The evaluation harness runs on real fluidsynth renders, and a subset may not get worse."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from music_analyzer.analysis import analyze
from music_analyzer.evaluation import SONGS, build, render, score

# regression floors on the project's own songs (beat F and AMLt 0.97-1.0; the 5/4 song's meter is
# read as 4, the one meter the corpus has least of; the 176 BPM song is heard at half time, 88 BPM:
# AMLt 0.98, beat F 0.66, its bar lines on no beat of the song's)
FLOORS = {"pop_120": 0.95, "ramp_96_128": 0.95, "waltz_3_4": 0.95, "five_4": 0.95,
          "fast_176": 0.95, "swing_108": 0.95, "jig_6_8": 0.95}
BEAT_F_FLOORS = {"fast_176": 0.6}  # beat F where it is not FLOORS' (AMLt always is)
BAR_FLOORS = {"five_4": 0.0, "fast_176": 0.0}  # downbeat F and segment starts on bar lines; 0.9 elsewhere


def test_ground_truth_is_exact() -> None:
    spec = next(s for s in SONGS if s.name == "intro_pickup_104")
    _, truth = build(spec)
    period = 60 / 104
    assert truth.beats[1] - truth.beats[0] == pytest.approx(period)
    assert truth.downbeats[0] == pytest.approx(1.0 + period), "one pickup beat before the first bar line"
    assert [s[2] for s in truth.sections] == list("ABAB")
    assert truth.sections[0][0] == pytest.approx(truth.downbeats[2]), "two bars of intro"


def test_scoring_is_perfect_on_the_truth_and_falls_off_the_beat() -> None:
    _, truth = build(SONGS[0])
    perfect = score(truth, truth.beats, truth.downbeats, truth.sections)
    assert perfect["beat_f"] == pytest.approx(1.0) and perfect["downbeat_f"] == 1.0 and perfect["pairwise_f"] == pytest.approx(1.0)
    offbeat = score(truth, truth.beats + 0.25, truth.downbeats + 0.25)
    assert offbeat["beat_f"] == 0.0 and offbeat["cmlt"] < 0.5, "off the beat (AMLt accepts the off-beat by definition)"


@pytest.mark.parametrize("name", sorted(FLOORS))
def test_subset_does_not_get_worse(name: str, tmp_path: Path) -> None:
    spec = next(s for s in SONGS if s.name == name)
    midi, truth = build(spec)
    analysis = analyze(render(midi, tmp_path / f"{name}.wav"))
    result = score(truth, np.array(analysis.beats), np.array(analysis.downbeats),
                   [(s.start, s.end, s.label) for s in analysis.segments])
    assert result["beat_f"] >= BEAT_F_FLOORS.get(name, FLOORS[name]) and result["amlt"] >= FLOORS[name]
    floor = BAR_FLOORS.get(name, 0.9)
    assert result["downbeat_f"] >= floor and result["starts_on_bars"] >= floor

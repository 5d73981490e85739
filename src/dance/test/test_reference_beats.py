"""``dance perform --reference-beats`` on development-corpus songs of three meters: the robot's
simulated motion measured against the songs' true beats, not against our own."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from dance.cli import main
from music_analyzer.corpus.build import make, plan


@pytest.mark.parametrize("meter", ["4/4", "3/4", "6/8"])
def test_the_dance_lands_on_the_true_beats(meter: str, tmp_path: Path) -> None:
    item = next(i for i in plan("dev", fast_only=True) if i.source == "mma" and i.meter == meter and i.effect == "clean")
    built = make(item, tmp_path)
    report = tmp_path / "report.json"
    assert main(["perform", str(tmp_path / built.audio), "--reference-beats", str(tmp_path / built.truth),
                 "--report", str(report)]) == 0
    truth = json.loads(report.read_text())["reference"]
    assert truth["beats"] >= 16
    assert truth["bas"] >= 0.5 and truth["bas"] >= truth["bas_chance"] + 0.25, truth
    assert truth["beat_offset_ms"]["median"] <= 40.0, truth
    # and the motion's stops are on the true beats, not only many. The 6/8 groove (66 dotted quarters
    # a minute) is danced at twice its beat (clip level 2), so at most half the clip's counts are
    # beats, and a bounce's top is a stop between two counts: its precision is about 0.4
    assert truth["precision"] >= truth["precision_chance"] + 0.2, truth

"""Reference beats files: the MIREX text form and the corpus JSON, and their bad forms."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from music_analyzer.corpus.truth import Truth
from music_analyzer.errors import AnalysisError
from music_analyzer.reference import load_reference_beats


def test_text_with_bar_positions_and_comments(tmp_path: Path) -> None:
    path = tmp_path / "song.beats"
    path.write_text("# time position\n0.50\t3\n1.00 1\n1.5,2\n\n2.0 3\n2.5 1  # bar line\n")
    truth = load_reference_beats(path)
    assert np.allclose(truth.beats, [0.5, 1.0, 1.5, 2.0, 2.5])
    assert np.allclose(truth.downbeats, [1.0, 2.5]) and truth.beats_per_bar == 3


def test_times_only_and_the_corpus_json_round_trip(tmp_path: Path) -> None:
    path = tmp_path / "song.txt"
    path.write_text("0.1\n0.6\n1.1\n")
    assert np.allclose(load_reference_beats(path).beats, [0.1, 0.6, 1.1])
    truth = Truth(beats=np.arange(8) * 0.5, downbeats=np.arange(2) * 2.0, beats_per_bar=4)
    truth.write_json(tmp_path / "song.json")
    again = load_reference_beats(tmp_path / "song.json")
    assert np.allclose(again.beats, truth.beats) and np.allclose(again.downbeats, truth.downbeats)
    truth.write_beats(tmp_path / "again.beats")
    assert np.array_equal(load_reference_beats(tmp_path / "again.beats").downbeats, truth.downbeats)


@pytest.mark.parametrize("content,message", [
    ("0.5\nabc\n", "line 2: expected 'time [bar position]'"),
    ("1.0\n0.5\n", "increasing"),
    ("1.0\n", "at least two are needed"),
])
def test_bad_text_files_name_the_file_and_the_problem(tmp_path: Path, content: str, message: str) -> None:
    path = tmp_path / "bad.beats"
    path.write_text(content)
    with pytest.raises(AnalysisError, match=re.escape(message)) as error:
        load_reference_beats(path)
    assert str(path) in str(error.value)


def test_bad_json_and_a_missing_file(tmp_path: Path) -> None:
    (tmp_path / "a.json").write_text(json.dumps({"times": [1, 2]}))
    with pytest.raises(AnalysisError, match="'beats' list"):
        load_reference_beats(tmp_path / "a.json")
    (tmp_path / "b.json").write_text("{not json")
    with pytest.raises(AnalysisError, match="not JSON"):
        load_reference_beats(tmp_path / "b.json")
    with pytest.raises(AnalysisError, match="no such reference beats file"):
        load_reference_beats(tmp_path / "missing.beats")

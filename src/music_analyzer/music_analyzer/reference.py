"""Reference beats (the truth of a song) from a file, to measure a dance against.

Two forms: a MIREX-style text file (``.beats``, ``.txt``, ...): one beat a line, its time in
seconds and optionally its position in the bar (1 on a bar line), separated by spaces, tabs or
a comma, ``#`` starting a comment; or the JSON of the evaluation corpus (``{"beats": [...],
"downbeats": [...], "beats_per_bar": n}``).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np

from music_analyzer.corpus.truth import Truth
from music_analyzer.errors import AnalysisError


def load_reference_beats(path: str | Path) -> Truth:
    """The beats (s) and bar lines of ``path``.

    Raises AnalysisError naming the file and the line or field for a missing file, a line that
    is not "time [position]", times that are negative or do not increase, or fewer than two beats.
    """
    path = Path(path)
    if not path.is_file():
        raise AnalysisError(f"{path}: no such reference beats file")
    text = path.read_text(errors="replace")
    truth = _from_json(path, text) if path.suffix.lower() == ".json" else _from_text(path, text)
    if truth.beats.size < 2:
        raise AnalysisError(f"{path}: {truth.beats.size} reference beat(s); at least two are needed")
    if np.any(truth.beats < 0) or np.any(np.diff(truth.beats) <= 0):
        raise AnalysisError(f"{path}: reference beat times must be >= 0 and increasing")
    return truth


def _from_json(path: Path, text: str) -> Truth:
    try:
        data = json.loads(text)
        beats = np.asarray(data["beats"], dtype=float)
        downbeats = np.asarray(data.get("downbeats", []), dtype=float)
        return Truth(beats=beats, downbeats=downbeats, beats_per_bar=int(data.get("beats_per_bar", 4)))
    except json.JSONDecodeError as error:
        raise AnalysisError(f"{path}: not JSON ({error.msg} at line {error.lineno})") from None
    except (KeyError, TypeError, ValueError) as error:
        raise AnalysisError(f"{path}: expected a 'beats' list of seconds (and optional 'downbeats'): {error}") from None


def _from_text(path: Path, text: str) -> Truth:
    times, positions = [], []
    for number, line in enumerate(text.splitlines(), start=1):
        fields = [f for f in re.split(r"[\s,]+", line.split("#", 1)[0].strip()) if f]
        if not fields:
            continue
        try:
            times.append(float(fields[0]))
            positions.append(int(float(fields[1])) if len(fields) > 1 else 0)
        except ValueError:
            raise AnalysisError(f"{path}, line {number}: expected 'time [bar position]', got {line.strip()!r}") from None
    beats, bar = np.asarray(times), np.asarray(positions)
    downbeats = beats[bar == 1] if np.any(bar == 1) else np.zeros(0)
    meter = int(bar.max()) if bar.size and bar.max() > 0 else 4
    return Truth(beats=beats, downbeats=downbeats, beats_per_bar=meter)

"""Ground truth of a song: its beats, bar lines, meter and sections, exact from the score.

The beat is the notated one: the quarter note in x/4, the half note in x/2 and the dotted
quarter in compound time (6/8, 9/8, 12/8). A bar holds ``beats_per_bar`` of them. The JSON
form is what ``dance perform --reference-beats`` reads; ``write_beats`` writes the MIREX
``.beats`` form (a time and its position in the bar, one beat per line).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np


@dataclass
class Truth:
    beats: np.ndarray  # s
    downbeats: np.ndarray  # s, every bar line (a subset of the beats' times)
    beats_per_bar: int = 4
    sections: list[tuple[float, float, str]] = field(default_factory=list)  # (start s, end s, label)

    def bar_positions(self) -> np.ndarray:
        """1-based position of every beat in its bar (1 on the bar lines), as MIREX counts."""
        if self.downbeats.size == 0:
            return np.ones(self.beats.size, dtype=int)
        index = np.searchsorted(self.downbeats, self.beats + 1e-6, side="right") - 1
        positions = np.ones(self.beats.size, dtype=int)
        for i, bar in enumerate(index):
            if bar >= 0:
                positions[i] = 1 + int(np.sum((self.beats < self.beats[i] - 1e-6) & (self.beats >= self.downbeats[bar] - 1e-6)))
            else:  # the pickup counts back from the first bar line
                before = int(np.sum((self.beats > self.beats[i] + 1e-6) & (self.beats < self.downbeats[0] - 1e-6)))
                positions[i] = self.beats_per_bar - before
        return positions

    def to_dict(self) -> dict[str, Any]:
        return {"beats": [round(float(t), 6) for t in self.beats],
                "downbeats": [round(float(t), 6) for t in self.downbeats],
                "beats_per_bar": int(self.beats_per_bar),
                "sections": [[round(float(a), 6), round(float(b), 6), label] for a, b, label in self.sections]}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Truth:
        return cls(beats=np.asarray(data["beats"], dtype=float), downbeats=np.asarray(data["downbeats"], dtype=float),
                   beats_per_bar=int(data.get("beats_per_bar", 4)),
                   sections=[(float(a), float(b), str(label)) for a, b, label in data.get("sections", [])])

    def write_json(self, path: Path) -> None:
        path.write_text(json.dumps(self.to_dict()) + "\n")

    def write_beats(self, path: Path) -> None:
        path.write_text("".join(f"{t:.6f}\t{p}\n" for t, p in zip(self.beats, self.bar_positions())))

    def within(self, start: float, end: float) -> Truth:
        """The part between ``start`` and ``end`` (s), shifted so that ``start`` is time zero."""

        def cut(times: np.ndarray) -> np.ndarray:
            return times[(times >= start - 1e-9) & (times < end - 1e-9)] - start

        sections = [(max(a, start) - start, min(b, end) - start, label) for a, b, label in self.sections if b > start and a < end]
        return Truth(beats=cut(self.beats), downbeats=cut(self.downbeats), beats_per_bar=self.beats_per_bar, sections=sections)


def grid_truth(bar_starts: np.ndarray, bar_beats: list[int], end: float, beat_times: np.ndarray) -> Truth:
    """Truth from bar lines (s) and the beat times (s) of the score's beat grid up to ``end``;
    the meter is the most common number of beats a bar."""
    beats = beat_times[beat_times <= end + 1e-9]
    downbeats = bar_starts[bar_starts <= end + 1e-9]
    values, counts = np.unique(np.asarray(bar_beats, dtype=int), return_counts=True)
    meter = int(values[np.argmax(counts)]) if values.size else 4
    return Truth(beats=beats, downbeats=downbeats, beats_per_bar=meter)

"""The music player's core: when each beat sounds, and a null audio output that keeps time."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class BeatClock:
    """Beats of a song scheduled from ``start`` (the instant the first audio sample sounds)."""

    beats: np.ndarray  # s from the first sample
    downbeats: set[float]
    segment_starts: np.ndarray  # s
    segment_ends: np.ndarray  # s
    labels: str
    start: float
    next_index: int = 0

    def due(self, now: float) -> list[tuple[int, float, bool, int, str]]:
        """Beats that have sounded since the last call: (index, song time, downbeat, segment, label)."""
        out = []
        while self.next_index < self.beats.size and self.start + self.beats[self.next_index] <= now:
            t = float(self.beats[self.next_index])
            segment = int(np.searchsorted(self.segment_starts, t, side="right") - 1)
            inside = 0 <= segment < self.segment_ends.size and t < self.segment_ends[segment]
            out.append((self.next_index, t, t in self.downbeats, segment if inside else -1,
                        self.labels[segment] if inside else ""))
            self.next_index += 1
        return out

    @property
    def finished(self) -> bool:
        return self.next_index >= self.beats.size

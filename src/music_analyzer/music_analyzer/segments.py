"""Cutting the beats into segments that start on bar lines.

Rule: the first segment starts on the first downbeat; beats before it are the pickup. Each
segment holds ``beats_per_segment`` beats; the next segment starts on the first downbeat at or
after the end of the previous one (in 4/4 with 16 beats they are contiguous; in 3/4 the two
beats to the next bar line are a gap the planner bridges). Beats after the last full segment
are the outro. During the pickup and the outro the robot holds or returns to its rest pose.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class SegmentBounds:
    first_beat: int  # index into the song's beats
    start: float  # s
    end: float  # s: the beat after the segment's last, or one period past the song's last beat
    beats: np.ndarray  # s


def cut_segments(beats: np.ndarray, downbeat_index: set[int], beats_per_segment: int) -> list[SegmentBounds]:
    if beats_per_segment < 1:
        raise ValueError(f"beats_per_segment must be >= 1, got {beats_per_segment}")
    period = float(np.median(np.diff(beats))) if beats.size > 1 else 0.5
    segments = []
    i = min(downbeat_index) if downbeat_index else 0
    while i + beats_per_segment <= beats.size:
        seg_beats = beats[i : i + beats_per_segment]
        end_index = i + beats_per_segment
        end = float(beats[end_index]) if end_index < beats.size else float(seg_beats[-1] + period)
        segments.append(SegmentBounds(first_beat=i, start=float(seg_beats[0]), end=end, beats=seg_beats))
        i = end_index
        while i < beats.size and i not in downbeat_index:
            i += 1
    return segments

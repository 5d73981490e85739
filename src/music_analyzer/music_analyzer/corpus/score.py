"""Scores of a tracker against the truth, with mir_eval."""

from __future__ import annotations

import mir_eval
import numpy as np

from music_analyzer.corpus.truth import Truth


def score(truth: Truth, beats: np.ndarray, downbeats: np.ndarray | None = None,
          segments: list[tuple[float, float, str]] | None = None, beats_per_bar: int | None = None) -> dict[str, float]:
    """mir_eval's beat F-measure, CMLt, AMLt (first 5 s trimmed, as mir_eval does), downbeat F,
    meter (1 when ``beats_per_bar`` is the truth's), segment starts on bar lines (within 70 ms),
    and the labels' pairwise F against the sections."""
    ref, est = mir_eval.beat.trim_beats(truth.beats), mir_eval.beat.trim_beats(np.asarray(beats))
    _, cmlt, _, amlt = mir_eval.beat.continuity(ref, est)
    out = {"beat_f": float(mir_eval.beat.f_measure(ref, est)), "cmlt": float(cmlt), "amlt": float(amlt)}
    if downbeats is not None:
        out["downbeat_f"] = float(mir_eval.beat.f_measure(truth.downbeats, np.asarray(downbeats)))
    if beats_per_bar is not None:
        out["meter"] = float(beats_per_bar == truth.beats_per_bar)
    if segments and truth.downbeats.size:
        starts = np.array([s[0] for s in segments])
        out["starts_on_bars"] = float(np.mean(np.min(np.abs(starts[:, None] - truth.downbeats[None, :]), axis=1) <= 0.07))
    if segments and len(truth.sections) > 1:
        lo, hi = max(truth.sections[0][0], segments[0][0]), min(truth.sections[-1][1], segments[-1][1])
        ref_i = np.array([[max(a, lo), min(b, hi)] for a, b, _ in truth.sections if b > lo and a < hi])
        ref_l = [lab for a, b, lab in truth.sections if b > lo and a < hi]
        est_i = np.array([[max(a, lo), min(b, hi)] for a, b, _ in segments if b > lo and a < hi])
        est_l = [lab for a, b, lab in segments if b > lo and a < hi]
        est_i, est_l = mir_eval.util.adjust_intervals(est_i - lo, est_l, t_min=0.0, t_max=hi - lo)
        ref_i, ref_l = mir_eval.util.adjust_intervals(ref_i - lo, ref_l, t_min=0.0, t_max=hi - lo)
        _, _, f = mir_eval.segment.pairwise(ref_i, ref_l, est_i, est_l, frame_size=0.1)
        out["pairwise_f"] = float(f)
    return out

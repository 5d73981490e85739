"""Scores of a tracker against the truth, with mir_eval, and what went wrong where they are low."""

from __future__ import annotations

import mir_eval
import numpy as np

from music_analyzer.corpus.truth import Truth

TOLERANCE = 0.07  # s: a beat or bar line this close to the truth's is on it, as mir_eval's F-measure counts


def _share_near(times: np.ndarray, targets: np.ndarray) -> float:
    if times.size == 0 or targets.size == 0:
        return 0.0
    return float(np.mean(np.min(np.abs(times[:, None] - targets[None, :]), axis=1) <= TOLERANCE))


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
        out["starts_on_bars"] = _share_near(starts, truth.downbeats)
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


ERROR_KINDS = ("right", "double tempo", "half tempo", "other tempo", "off-beat", "beats astray", "meter",
               "bar phase flipped", "bar phase partly")


def error_kind(truth: Truth, beats: np.ndarray, downbeats: np.ndarray, beats_per_bar: int) -> str:
    """The first thing wrong with a song's beats and bar lines, one of ``ERROR_KINDS``: the beat
    level (our median beat interval against the truth's: twice as fast, half as fast, another
    ratio), the beats' phase at the right level (70 % or more halfway between the true ones:
    off-beat; fewer than 80 % on them otherwise: astray), the meter, and then the bar lines (fewer
    than 20 % of ours on true ones: the phase flipped for the whole song; fewer than 80 %: partly).
    Only the beats and bar lines within the truth's span count."""
    if truth.beats.size < 2:
        raise ValueError("error_kind needs a truth of two beats or more")
    lo, hi = truth.beats[0] - TOLERANCE, truth.beats[-1] + TOLERANCE
    beats = np.asarray(beats, dtype=float)
    beats = beats[(beats >= lo) & (beats <= hi)]
    if beats.size < 2:
        return "beats astray"
    ratio = float(np.median(np.diff(beats)) / np.median(np.diff(truth.beats)))
    if not 0.87 <= ratio <= 1.15:
        return "double tempo" if 0.43 <= ratio <= 0.57 else "half tempo" if 1.75 <= ratio <= 2.3 else "other tempo"
    if _share_near(beats, truth.beats) < 0.8:
        halfway = truth.beats[:-1] + np.diff(truth.beats) / 2
        return "off-beat" if _share_near(beats, halfway) >= 0.7 else "beats astray"
    if beats_per_bar != truth.beats_per_bar:
        return "meter"
    downbeats = np.asarray(downbeats, dtype=float)
    on_bars = _share_near(downbeats[(downbeats >= lo) & (downbeats <= hi)], truth.downbeats)
    return "right" if on_bars >= 0.8 else "bar phase flipped" if on_bars < 0.2 else "bar phase partly"

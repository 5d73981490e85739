"""Plots for the CLI: the analysis (the beat network's activations, beats, bar lines, segments)
and the plan timeline."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from dance_planner.planner import Plan  # noqa: E402
from music_analyzer.analysis import MusicAnalysis  # noqa: E402
from music_analyzer.audio import ANALYSIS_SR, load_audio  # noqa: E402
from music_analyzer.beat_features import FPS  # noqa: E402
from music_analyzer.beats import activations  # noqa: E402

COLORS = plt.get_cmap("tab10")


def _segments(ax: plt.Axes, analysis: MusicAnalysis) -> None:
    for s in analysis.segments:
        ax.axvspan(s.start, s.end, color=COLORS(s.cluster % 10), alpha=0.25)
        ax.text((s.start + s.end) / 2, 0.92, s.label, transform=ax.get_xaxis_transform(), ha="center", weight="bold")


def plot_analysis(analysis: MusicAnalysis, path: Path) -> None:
    act = activations(load_audio(analysis.audio, ANALYSIS_SR), ANALYSIS_SR)
    t = np.arange(act.beat.size) / FPS
    fig, ax = plt.subplots(figsize=(14, 3.5))
    _segments(ax, analysis)
    ax.plot(t, act.beat, color="black", lw=0.6, label="beat activation")
    ax.plot(t, act.downbeat, color="tab:red", lw=0.5, alpha=0.7, label="bar-line activation")
    ax.vlines(analysis.beats, 0, 0.5, color="tab:blue", lw=0.6, label="beats")
    ax.vlines(analysis.downbeats, 0, 0.8, color="tab:red", lw=1.2, label="downbeats")
    ax.set_xlabel("time (s)")
    ax.set_title(f"{Path(analysis.audio).name}: {analysis.tempo_bpm:.1f} BPM, structure {analysis.labels}")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_plan(analysis: MusicAnalysis, plan: Plan, path: Path) -> None:
    criteria = list(plan.criteria)
    fig, axes = plt.subplots(2, 1, figsize=(14, 5), sharex=True, gridspec_kw={"height_ratios": [1, 1.4]})
    top, bottom = axes
    _segments(top, analysis)
    for s in plan.segments:
        top.text((s.start + s.end) / 2, 0.45, s.clip.replace("~mirrored", "\n(mirrored)"), ha="center", va="center",
                 fontsize=8, transform=top.get_xaxis_transform())
    top.set_yticks([])
    top.set_title(f"{Path(plan.audio).name}: solver {plan.solver}, score E = {plan.score:.3f}")
    width = [(s.end - s.start) / (len(criteria) + 1) for s in plan.segments]
    for c, name in enumerate(criteria):
        xs = [s.start + (c + 0.5) * w for s, w in zip(plan.segments, width)]
        bottom.bar(xs, [s.scores[name] for s in plan.segments], width=width, color=COLORS(c), label=name, align="edge")
    bottom.set_ylim(0, 1.05)
    bottom.set_ylabel("criterion score")
    bottom.set_xlabel("time (s)")
    bottom.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=len(criteria), fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)

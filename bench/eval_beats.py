"""The beat, downbeat and structure evaluation (music_analyzer.evaluation): every song of the set
rendered with fluidsynth, scored with mir_eval, our tracker beside librosa's default (its
downbeats: every bar's worth of its beats from its first). Prints JSON and a Markdown table.

    .venv/bin/python bench/eval_beats.py [--songs pop_120,waltz_3_4] [--out DIR]
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np

from music_analyzer.analysis import analyze
from music_analyzer.audio import ANALYSIS_SR, load_audio
from music_analyzer.beats import track_beats_librosa
from music_analyzer.evaluation import SONGS, build, render, score

METRICS = ("beat_f", "cmlt", "amlt", "downbeat_f", "starts_on_bars", "pairwise_f")


def evaluate(names: list[str] | None, folder: Path) -> dict:
    rows = []
    for spec in SONGS:
        if names and spec.name not in names:
            continue
        midi, truth = build(spec)
        wav = render(midi, folder / f"{spec.name}.wav")
        analysis = analyze(wav)
        ours = score(truth, np.array(analysis.beats), np.array(analysis.downbeats),
                     [(s.start, s.end, s.label) for s in analysis.segments])
        _, beats = track_beats_librosa(load_audio(wav, ANALYSIS_SR), ANALYSIS_SR)
        per_bar = spec.beats_per_bar // 3 if spec.compound else spec.beats_per_bar
        baseline = score(truth, beats, beats[::per_bar])
        rows.append({"song": spec.name, "ours": ours, "librosa": baseline, "labels": analysis.labels,
                     "true_labels": spec.sections, "tempo_bpm": round(analysis.tempo_bpm, 1), "beats_per_bar": analysis.beats_per_bar})
    mean = {who: {m: float(np.mean([r[who][m] for r in rows if m in r[who]])) for m in METRICS if any(m in r[who] for r in rows)}
            for who in ("ours", "librosa")}
    return {"benchmark": "beat_evaluation", "rows": rows, "mean": mean,
            "targets": {"beat_f": 0.85, "amlt": 0.95, "starts_on_bars": 0.9, "pairwise_f": 0.8}}


def table(result: dict) -> str:
    head = "| song | ours: beat F / CMLt / AMLt / downbeat F / on bars / pairwise F | librosa: beat F / CMLt / AMLt / downbeat F | labels (true) |"
    lines = [head, "|---|---|---|---|"]

    def cells(scores: dict, keys: tuple[str, ...]) -> str:
        return " / ".join(f"{scores[k]:.2f}" if k in scores else "–" for k in keys)

    for r in result["rows"] + [{"song": "**mean**", "ours": result["mean"]["ours"], "librosa": result["mean"]["librosa"], "labels": "", "true_labels": ""}]:
        lines.append(f"| {r['song']} | {cells(r['ours'], METRICS)} | {cells(r['librosa'], METRICS[:4])} | "
                     f"{r['labels']} ({r['true_labels']}) |" if r["labels"] else
                     f"| {r['song']} | {cells(r['ours'], METRICS)} | {cells(r['librosa'], METRICS[:4])} | |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--songs", help="comma-separated song names (default: all)")
    parser.add_argument("--out", help="keep the rendered songs here")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(args.out or scratch)
        folder.mkdir(parents=True, exist_ok=True)
        result = evaluate(args.songs.split(",") if args.songs else None, folder)
    print(table(result))
    print(json.dumps(result))


if __name__ == "__main__":
    main()

"""The dance against the true beats, on corpus songs: each song is analysed, planned (ours or a
baseline), physics-checked and danced in MuJoCo with the calibrated latency, as `dance experiment`
dances it, and the simulated motion beats are scored against the song's true beats (true bas, its
chance level, the median offset, the hit rate) and against the beats we found (bas). With several
--alignment-term values, each song is planned once with each: the beat criterion C1 weighs a
clip's predicted alignment a as F + (1 - F) a^X, and a clip of a below M is no candidate where
another reaches M (dance_planner.problem.ALIGNMENT_EXPONENT X, ALIGNMENT_FLOOR F, MIN_ALIGNMENT M);
each term's difference from the first is given with a paired bootstrap 95 % interval over the
songs. ``--clips`` dances another clip library; ``--baseline`` takes an earlier run's --json (of
another library, say) and gives the first term's differences from that run's first term on the
songs both danced, with the same interval. About 3 s a song and term here.

    .venv/bin/python bench/eval_dance.py --corpus corpus --part dev --every 13 --count 100 --alignment-term 0.5,0,0.3 --alignment-term 1,0.5,0
    .venv/bin/python bench/eval_dance.py --corpus corpus --part dev --clips my_clips --json mine.json
    .venv/bin/python bench/eval_dance.py --corpus corpus --part dev --baseline mine.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from compare import difference_text, paired_differences  # noqa: E402
from report import emit  # noqa: E402

import dance_planner.problem as problem  # noqa: E402
from dance.calibration import read_latency_offset  # noqa: E402
from dance.experiment import corpus_songs, dance_once, reference_for  # noqa: E402
from dance_nodes.parameters import CRITERIA  # noqa: E402
from dance_planner.planner import BASELINES  # noqa: E402
from motion_library.errors import ClipError  # noqa: E402
from motion_library.library import MotionLibrary  # noqa: E402
from music_analyzer.analysis import MusicAnalysis, analyze  # noqa: E402
from music_analyzer.corpus.split import PARTS  # noqa: E402

METRICS = ("true_bas", "true_bas_chance", "bas", "true_offset_median_ms", "true_hit_rate", "true_precision",
           "true_precision_chance", "true_density")


Term = tuple[float, float, float]  # exponent, floor, least alignment


def _alignment_term(text: str) -> Term:
    """X[,F[,M]]: the exponent X in [0, 10), the floor F in [0, 1] (default 0) and the least
    alignment M in [0, 1] (default the planner's)."""
    try:
        values = [float(p) for p in text.split(",")]
    except ValueError:
        values = []
    if not 1 <= len(values) <= 3 or not 0.0 <= values[0] < 10.0 or not all(0.0 <= v <= 1.0 for v in values[1:]):
        raise argparse.ArgumentTypeError(f"expected X[,F[,M]] with an exponent X in [0, 10), a floor F and a least alignment M "
                                         f"in [0, 1], got {text!r}")
    defaults = (0.0, 0.0, problem.MIN_ALIGNMENT)
    return values[0], *(values[1:] + list(defaults[len(values):]))  # type: ignore[return-value]


def _label(exponent: float, floor: float, least: float) -> str:
    return (f"{floor:g} + {1 - floor:g} a^{exponent:g}" if floor else f"a^{exponent:g}") + f", a >= {least:g}"


def dance(analysis: MusicAnalysis, library: MotionLibrary, method: str, latency_offset: float,
          reference: np.ndarray | None) -> dict:
    """One song planned with ``method`` (ours or a baseline) and danced; its measures and criteria."""
    plan, measured = dance_once(analysis, library, library, method, latency_offset, reference)
    return {**{m: measured[m] for m in METRICS}, "fell": bool(measured["fell"]),
            "criteria": {k: round(float(v), 4) for k, v in plan.criteria.items()}, "clips": [s.clip for s in plan.segments]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--corpus", type=Path, default=Path("corpus"))
    parser.add_argument("--part", choices=PARTS, default="dev")
    parser.add_argument("--every", type=int, default=13, metavar="K", help="every K-th song of the part, its sources in turn")
    parser.add_argument("--offset", type=int, default=0, metavar="J", help="starting from the J-th")
    parser.add_argument("--count", type=int, default=100, metavar="N", help="at most N songs")
    parser.add_argument("--method", choices=("ours", *BASELINES), default="ours")
    parser.add_argument("--alignment-term", type=_alignment_term, action="append", metavar="X[,F[,M]]",
                        help="C1's alignment term F + (1 - F) a^X and the least alignment M of a candidate (repeatable; "
                             f"default the planner's: {problem.ALIGNMENT_EXPONENT:g},{problem.ALIGNMENT_FLOOR:g},{problem.MIN_ALIGNMENT:g})")
    parser.add_argument("--clips", action="append", metavar="FOLDER",
                        help="the clip library: a folder of clip files or a section (composed, mocap); repeatable "
                             "(default: the bundled composed clips)")
    parser.add_argument("--baseline", type=Path, metavar="JSON", help="an earlier run's --json: the first term's differences from its first term")
    parser.add_argument("--json", type=Path, help="also write the result here")
    args = parser.parse_args()
    baseline = read_baseline(parser, args.baseline) if args.baseline else None
    if args.every < 1 or args.offset < 0 or args.count < 1:
        parser.error(f"--every >= 1, --offset >= 0, --count >= 1; got {args.every}, {args.offset}, {args.count}")
    terms = args.alignment_term or [(problem.ALIGNMENT_EXPONENT, problem.ALIGNMENT_FLOOR, problem.MIN_ALIGNMENT)]
    if len(set(terms)) != len(terms):
        parser.error("--alignment-term: each term once")
    try:
        library = MotionLibrary(args.clips)
    except ClipError as error:
        parser.error(f"--clips: {error}")
    try:
        songs = corpus_songs(args.corpus, 10**9, args.part)[args.offset::args.every][:args.count]
    except FileNotFoundError as error:
        parser.error(f"--corpus: {error}")
    if not songs:
        parser.error(f"--corpus {args.corpus} --part {args.part}: no song with beats at offset {args.offset}")
    latency = read_latency_offset()
    rows, started = [], time.perf_counter()
    for song in songs:
        analysis, reference = analyze(song), reference_for(song)
        row: dict = {"song": song.name}
        for term in terms:
            problem.ALIGNMENT_EXPONENT, problem.ALIGNMENT_FLOOR, problem.MIN_ALIGNMENT = term
            row[_label(*term)] = dance(analysis, library, args.method, latency, reference)
        rows.append(row)
        print(f"{song.name}: " + " ".join(f"{_label(*t)} {row[_label(*t)]['true_bas']:.2f}" for t in terms), file=sys.stderr, flush=True)
    labels = [_label(*t) for t in terms]
    values = {x: np.array([[r[x][m] for m in METRICS] for r in rows]) for x in labels}
    result: dict = {"benchmark": "dance_evaluation", "part": args.part, "method": args.method, "songs": len(rows),
                    "clips": [str(f) for f in library.folders],
                    "latency_offset_s": latency, "seconds": round(time.perf_counter() - started, 1),
                    "mean": {x: dict(zip(METRICS, np.round(np.nanmean(values[x], axis=0), 3).tolist())) for x in labels},
                    "fell": {x: int(sum(r[x]["fell"] for r in rows)) for x in labels}, "difference": {}, "rows": rows}
    lines = [f"| C1 alignment term ({args.method}) | songs | " + " | ".join(METRICS) + " | fell |", "|---|---|" + "---|" * (len(METRICS) + 1)]
    for x in labels:
        lines.append(f"| {x} | {len(rows)} | " + " | ".join(f"{v:.3f}" for v in np.nanmean(values[x], axis=0)) + f" | {result['fell'][x]} |")
    for x in labels[1:]:
        difference = np.nan_to_num(values[x] - values[labels[0]])
        result["difference"][x] = paired_differences(difference, METRICS)
        ups = int((difference[:, 0] > 0.05).sum())
        downs = int((difference[:, 0] < -0.05).sum())
        lines.append(f"| {x} - {labels[0]}, true bas | | {difference_text(*result['difference'][x]['true_bas'])} ({ups} up, {downs} down) | | | | | |")
    if baseline is not None:
        lines += against_baseline(rows, labels[0], baseline, result)
    emit(lines, result, args.json)


def read_baseline(parser: argparse.ArgumentParser, path: Path) -> dict[str, dict]:
    """An earlier run's first term, by song, or a parser error naming the file and what is wrong."""
    try:
        earlier = json.loads(path.read_text())
        first = next(iter(earlier["mean"]))
        return {row["song"]: row[first] for row in earlier["rows"]}
    except (OSError, ValueError, KeyError, StopIteration, TypeError) as error:
        parser.error(f"--baseline {path}: not the --json of bench/eval_dance.py ({type(error).__name__}: {error})")


def against_baseline(rows: list[dict], label: str, baseline: dict[str, dict], result: dict) -> list[str]:
    """The ``label`` term's differences from the baseline's on the songs both danced: the measures
    and the plan's criteria, each with its paired interval (also into ``result``)."""
    common = [r for r in rows if r["song"] in baseline]
    if not common:
        return ["no song of the baseline was danced here"]
    # a run of an earlier version may lack the newer measures: those are left out, not taken as 0
    measures = [m for m in METRICS if all(m in baseline[r["song"]] for r in common)]
    names = [*measures, *(f"C {c}" for c in CRITERIA)]

    def values(measured: dict) -> list[float]:
        return [measured[m] for m in measures] + [measured["criteria"].get(c, np.nan) for c in CRITERIA]

    difference = np.nan_to_num(np.array([values(r[label]) for r in common]) - np.array([values(baseline[r["song"]]) for r in common]))
    result["against_baseline"] = {"songs": len(common), "difference": paired_differences(difference, names),
                                  "fell": int(sum(r[label]["fell"] for r in common)) - int(sum(baseline[r["song"]]["fell"] for r in common))}
    ups, downs = int((difference[:, 0] > 0.05).sum()), int((difference[:, 0] < -0.05).sum())
    lines = [f"| {label} - the baseline's, {len(common)} songs | difference [95 % interval] |", "|---|---|"]
    lines += [f"| {n} | {difference_text(*result['against_baseline']['difference'][n])} |" for n in names]
    lines.append(f"| songs up / down by more than 0.05 true bas | {ups} / {downs} |")
    lines.append(f"| falls, more than the baseline's | {result['against_baseline']['fell']} |")
    return lines


if __name__ == "__main__":
    main()

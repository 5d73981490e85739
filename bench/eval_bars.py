"""Bar networks compared with the beats held fixed. Each candidate's members (``.npz`` files written
by scripts/train_beat_network.py --network bar) read the bar features at the beats the shipped
tracker finds, and their bar lines, meter and segment starts are scored against the truth beside
the shipped bar network's, with a paired bootstrap 95 % interval of each difference (the songs
resampled 2000 times): a difference whose interval holds 0 is not one the songs can tell apart.
With --cache, each song's beat network pass (most of the time) is kept, and a second comparison
on the 210 development validation songs takes 11 s here instead of 66 s. A song the analysis
refuses as having no steady beat (the organ hymn held out) is scored here as tracked, where
bench/eval_beats.py scores it 0, so the two agree where no song is refused.

    .venv/bin/python bench/eval_bars.py --corpus corpus --part dev --validation --cache /tmp/bar-eval --candidate new=a.npz,b.npz [--candidate ...]
    .venv/bin/python bench/eval_bars.py --part own --candidate new=a.npz
    .venv/bin/python bench/eval_bars.py --corpus corpus --part dev --validation --cache /tmp/bar-eval --bar-decoder weight=0.5,prior=0.35

--bar-decoder decodes the candidates' bar lines with other settings of dbn.BarDecoder (without
--candidate: the shipped bar network's, beside the shipped decoder).

Cross-validation over the training songs (the shipped networks learnt them): with --folds N
--fold K, the training songs of fold K are tracked with --beat-model (a beat network trained
without them, scripts/train_beat_network.py --folds N --leave-out K), and the candidates are scored
beside --baseline (a bar network trained without them the way the shipped one is) instead of the
shipped bar network.

    .venv/bin/python bench/eval_bars.py --corpus corpus --folds 2 --fold 0 --beat-model beat0.npz --baseline base0.npz --candidate new=new0.npz --json fold0.json
    .venv/bin/python bench/eval_bars.py --pool fold0.json fold1.json

--pool scores the folds' songs together: one mean and one interval over all of them.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import time
from dataclasses import dataclass, field, fields, replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from compare import (  # noqa: E402
    add_fold_arguments,
    add_song_arguments,
    check_fold,
    difference_text,
    paired_differences,
    parse_members,
    parse_settings,
    settable,
)
from eval_beats import _segments_of, corpus_songs  # noqa: E402
from report import emit  # noqa: E402

from music_analyzer.audio import ANALYSIS_SR, load_audio  # noqa: E402
from music_analyzer.beat_features import FPS  # noqa: E402
from music_analyzer.beat_network import Ensemble, load_network, model_paths  # noqa: E402
from music_analyzer.beats import Activations, activations, bar_line_probabilities, beat_frames, reads_wide_network  # noqa: E402
from music_analyzer.corpus.score import score  # noqa: E402
from music_analyzer.corpus.truth import Truth  # noqa: E402
from music_analyzer.dbn import BarDecoder  # noqa: E402

METRICS = ("downbeat_f", "meter", "starts_on_bars")
SHIPPED = "shipped"
BASELINE = "baseline"


@dataclass(frozen=True)
class Candidate:
    name: str
    network: Ensemble
    decoder: BarDecoder = field(default_factory=BarDecoder)


def parse_candidate(parser: argparse.ArgumentParser, text: str) -> Candidate:
    """``NAME=member.npz[,member.npz...]`` as a bar network, or a parser error naming what is wrong."""
    name, _, files = text.partition("=")
    if not name or not files or name in (SHIPPED, BASELINE):
        parser.error(f"--candidate {text}: expected NAME=member.npz[,member.npz...] with a NAME other than {SHIPPED!r} and {BASELINE!r}")
    return Candidate(name, parse_members(parser, f"--candidate {name}", files, outputs=1))


@dataclass(frozen=True)
class Tracker:
    """The beat and wide beat networks the songs are tracked with (None: the shipped ones; beat
    members given alone also find the beats, beats.activations) and the name their activations
    are cached under."""
    network: Ensemble | None
    wide_network: Ensemble | None
    made_by: str

    @classmethod
    def of(cls, network: Ensemble | None, paths: list[Path], wide_network: Ensemble | None = None,
           wide_paths: tuple[Path, ...] = ()) -> Tracker:
        # the cache's format is in the name: an entry written before the evidence was kept is not read
        text = b"evidence" + b"".join(p.read_bytes() for p in paths) + b"wide" + b"".join(p.read_bytes() for p in wide_paths)
        return cls(network, wide_network, hashlib.sha1(text).hexdigest()[:12])


def add_tracker_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--beat-model", metavar="FILES",
                        help="the beat network's members, comma-separated (default: the shipped ones); without "
                             "--wide-beat-model they also find the beats, as one network for both")
    parser.add_argument("--wide-beat-model", metavar="FILES",
                        help="the wide beat network's members (what finds the beats), comma-separated (default: the shipped ones)")


def parse_tracker(parser: argparse.ArgumentParser, args: argparse.Namespace) -> Tracker:
    """The Tracker that ``add_tracker_arguments``' options name, or a parser error naming the one that is wrong."""
    network = parse_members(parser, "--beat-model", args.beat_model, outputs=2) if args.beat_model else None
    paths = [Path(f) for f in args.beat_model.split(",")] if args.beat_model else model_paths("beat")
    if args.wide_beat_model:
        wide = parse_members(parser, "--wide-beat-model", args.wide_beat_model, outputs=2)
        return Tracker.of(network, paths, wide, tuple(Path(f) for f in args.wide_beat_model.split(",")))
    return Tracker.of(network, paths, None, tuple(model_paths("wide_beat")) if reads_wide_network(network, None) else ())


def tracked(path: Path, cache: Path | None, tracker: Tracker) -> tuple[Activations, np.ndarray]:
    """The tracker's beat network's activations of the song at ``path`` and the beats found in them."""
    stored = None
    if cache is not None:
        stored = cache / f"{path.stem}.{tracker.made_by}.npz"
        if stored.is_file():
            with np.load(stored) as z:
                act = Activations(beat=z["beat"], downbeat=z["downbeat"], level_db=z["level_db"], features=z["features"],
                                  evidence=z["evidence"], tempo_prior_weight=float(z["tempo_prior_weight"]))
                return act, z["frames"]
    act = activations(load_audio(path, ANALYSIS_SR), ANALYSIS_SR, network=tracker.network, wide_network=tracker.wide_network)
    frames = beat_frames(act)
    if stored is not None:
        cache.mkdir(parents=True, exist_ok=True)
        np.savez(stored, beat=act.beat, downbeat=act.downbeat, level_db=act.level_db, features=act.features,
                 evidence=act.evidence, tempo_prior_weight=act.tempo_prior_weight, frames=frames)
    return act, frames


def bar_scores(candidate: Candidate, act: Activations, frames: np.ndarray, truth: Truth) -> dict[str, float]:
    bars = candidate.decoder.decode(bar_line_probabilities(act, frames, candidate.network))
    times = frames / FPS
    downbeats = times[bars.positions == 0]
    result = score(truth, times, downbeats, _segments_of(times, downbeats) or None, bars.beats_per_bar)
    return {m: result[m] for m in METRICS}


def summarise(rows: list[dict], names: list[str], part: str, seconds: float, metrics: tuple[str, ...] = METRICS,
              benchmark: str = "bar_evaluation", what: str = "bar network") -> tuple[list[str], dict]:
    """The table and the result of ``rows`` (one a song, each of ``names`` scored on ``metrics``), the
    first name the reference each other's difference is taken from."""
    reference = names[0]
    values = {n: np.array([[r[n][m] for m in metrics] for r in rows]) for n in names}
    sources = sorted({r["source"] for r in rows})
    result: dict = {"benchmark": benchmark, "part": part, "songs": len(rows), "metrics": list(metrics), "reference": reference,
                    "mean": {n: dict(zip(metrics, np.round(values[n].mean(axis=0), 3).tolist())) for n in names},
                    "by_source": {s: {n: dict(zip(metrics, np.round(values[n][[r["source"] == s for r in rows]].mean(axis=0), 3).tolist()))
                                      for n in names} for s in sources},
                    "difference": {}, "seconds": round(seconds, 1), "rows": rows}
    lines = [f"| {what} | songs | " + " | ".join(metrics) + " |", "|---|---|" + "---|" * len(metrics)]
    for n in names:
        cells = [f"{v:.3f}" for v in values[n].mean(axis=0)]
        if n != reference:
            result["difference"][n] = paired_differences(values[n] - values[reference], metrics)
            cells = [f"{c} ({difference_text(*result['difference'][n][m])})" for c, m in zip(cells, metrics)]
        lines.append(f"| {n} | {len(rows)} | " + " | ".join(cells) + " |")
    return lines, result


def pooled(parser: argparse.ArgumentParser, paths: list[Path]) -> tuple[list[str], dict]:
    """The folds' results (each written with --json) as one, the songs of every fold together."""
    rows: list[dict] = []
    names: list[str] | None = None
    for path in paths:
        try:
            result = json.loads(path.read_text())
            found = [result["reference"], *(n for n in result["mean"] if n != result["reference"])]
            rows += result["rows"]
        except (OSError, ValueError, KeyError, TypeError) as error:
            parser.error(f"--pool: {path}: not a result written by eval_bars.py --json ({error})")
        if names is not None and found != names:
            parser.error(f"--pool: {path} compares {', '.join(found)}, the files before it {', '.join(names)}: pool the same comparison")
        names = found
    assert names is not None
    return summarise(rows, names, "pooled", 0.0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_song_arguments(parser)
    parser.add_argument("--candidate", action="append", default=[], metavar="NAME=FILES",
                        help="a bar network to compare with the shipped one: its members' .npz files, comma-separated")
    add_fold_arguments(parser, "--beat-model and --baseline trained without them")
    add_tracker_arguments(parser)
    parser.add_argument("--baseline", metavar="FILES", help="the bar network the candidates are compared with (default: the shipped one)")
    parser.add_argument("--bar-decoder", metavar="SETTINGS",
                        help="the candidates' bar decoder, dbn.BarDecoder's NAME=VALUE,... (weight, prior, meter_change, restart; "
                             "the rest as shipped); without --candidate, the reference's bar network decoded so is the candidate")
    parser.add_argument("--cache", type=Path, help="keep each song's beat network pass here")
    parser.add_argument("--json", type=Path, help="also write the result here")
    parser.add_argument("--pool", type=Path, nargs="+", metavar="JSON",
                        help="instead of scoring: the results of the folds (--json of each) as one")
    args = parser.parse_args()
    if args.pool:
        lines, result = pooled(parser, args.pool)
        emit(lines, result, args.json)
        return
    check_fold(parser, args)
    if args.fold is not None and (args.beat_model is None or args.baseline is None):
        parser.error("--fold needs --beat-model and --baseline trained without that fold: the shipped ones learnt its songs")
    tracker = parse_tracker(parser, args)
    reference = (Candidate(BASELINE, parse_members(parser, "--baseline", args.baseline, outputs=1)) if args.baseline
                 else Candidate(SHIPPED, load_network("bar")))
    candidates = [reference, *(parse_candidate(parser, c) for c in args.candidate)]
    if args.bar_decoder:
        decoder = parse_settings(parser, "--bar-decoder", args.bar_decoder, BarDecoder, settable(BarDecoder, ("meters",)))
        candidates = [reference, *(replace(c, decoder=decoder) for c in candidates[1:] or [replace(reference, name=args.bar_decoder)])]
    names = [c.name for c in candidates]
    if len(set(names)) != len(names):
        parser.error(f"--candidate: each NAME once, got {', '.join(names[1:])}")
    rows = []
    started = time.perf_counter()
    with corpus_songs(parser, args) as songs:
        for name, source, path, truth in songs:
            act, frames = tracked(path, args.cache, tracker)
            if truth.beats.size < 2 or frames.size < 2:
                continue
            rows.append({"song": name, "source": source, **{c.name: bar_scores(c, act, frames, truth) for c in candidates}})
            print(f"{name}: " + " ".join(f"{c.name} {rows[-1][c.name]['downbeat_f']:.2f}" for c in candidates), file=sys.stderr, flush=True)
    if not rows:
        parser.error("no song with beats to score")
    lines, result = summarise(rows, names, args.part, time.perf_counter() - started)
    result["bar_decoders"] = {c.name: {f.name: getattr(c.decoder, f.name) for f in fields(BarDecoder)} for c in candidates}
    emit(lines, result, args.json)


if __name__ == "__main__":
    main()

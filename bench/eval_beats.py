"""Beat, bar and meter evaluation on music this project did not write (the evaluation corpus,
music_analyzer.corpus), and on the project's own ten songs as a regression set. Ours (the whole
``dance analyze``) beside librosa's default, and madmom and BeatNet when installed; means per source and
overall; prints a Markdown table and one JSON line.

    .venv/bin/python -m music_analyzer.corpus build --out corpus          # once (29-36 min here)
    .venv/bin/python bench/eval_beats.py --corpus corpus --part heldout [--peers librosa,madmom,beatnet,chance] [--limit N] [--every K]
    .venv/bin/python bench/eval_beats.py --part own
    .venv/bin/python bench/eval_beats.py --corpus corpus --part dev --validation --tempo-drift 0.03,30

A second table sorts our songs by what went wrong first (``corpus.score.error_kind``: the beat level,
the beats' phase, the meter, the bar lines' phase) with the beat F and the segment starts each kind
loses.

``--beat-model``, ``--wide-beat-model`` and ``--bar-model`` score ours with other beat, wide beat
or bar network members (the whole tracker, where bench/eval_bars.py holds the shipped beats
fixed; ``--beat-model`` alone finds the beats too, as one network for both, so the shipped beat
network alone is ``--beat-model`` with its three files), ``--bar-phase-model`` with bar members
that decode the bar phase alone, in the meter the bar network gives, and ``--baseline`` a
result written before with ``--json`` beside this one: each metric's mean difference over the
songs both scored, with a paired bootstrap 95 % interval (the songs resampled), so that a change
the songs cannot tell apart is seen as one.

    .venv/bin/python bench/eval_beats.py --corpus corpus --part dev --validation --peers "" --json shipped.json
    .venv/bin/python bench/eval_beats.py --corpus corpus --part dev --validation --peers "" --beat-model a.npz,b.npz --baseline shipped.json
    .venv/bin/python bench/eval_beats.py --corpus corpus --part dev --validation --peers "" --beat-model a.npz,b.npz --bar-model c.npz,d.npz --baseline shipped.json

``--fold K`` scores the training songs of fold K (``corpus.split.training_fold``, by source unit)
with ``--beat-model`` a beat network trained without them (``scripts/train_beat_network.py --folds 2
--leave-out K``): several hundred songs it never heard, where the validation seventh has 210. The
beats are scored as on new songs; the bar lines are not (the shipped bar network learnt them).

    .venv/bin/python bench/eval_beats.py --corpus corpus --part dev --fold 0 --peers "" --beat-model beat_fold0.npz --json fold0.json
    .venv/bin/python bench/eval_beats.py --pool fold0.json fold1.json [--baseline base0.json base1.json]

``--pool`` scores the folds' results as one set of songs (each song once), and ``--baseline`` takes
one result a fold as well.

``--tempo-drift A,P`` lays a slow tempo drift over each song and its truth (corpus.drift: the
tempo wanders by up to A of it, over P s), the phase of the drift chosen by the song's name.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
import zlib
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import soundfile as sf

sys.path.insert(0, str(Path(__file__).resolve().parent))

from compare import add_fold_arguments, add_song_arguments, check_fold, difference_text, paired_differences, parse_members  # noqa: E402
from peers import beatnet_track, chance, librosa_track, madmom_track, parse_peers  # noqa: E402
from report import emit  # noqa: E402

from music_analyzer.analysis import analyze  # noqa: E402
from music_analyzer.audio import ANALYSIS_SR, load_audio  # noqa: E402
from music_analyzer.beat_network import Ensemble  # noqa: E402
from music_analyzer.corpus.build import load  # noqa: E402
from music_analyzer.corpus.drift import TempoDrift  # noqa: E402
from music_analyzer.corpus.score import ERROR_KINDS, error_kind, score  # noqa: E402
from music_analyzer.corpus.split import is_validation, training_fold  # noqa: E402
from music_analyzer.corpus.truth import Truth  # noqa: E402
from music_analyzer.errors import AnalysisError  # noqa: E402
from music_analyzer.evaluation import SONGS, build, render  # noqa: E402
from music_analyzer.segments import cut_segments  # noqa: E402

METRICS = ("beat_f", "cmlt", "amlt", "downbeat_f", "meter", "starts_on_bars", "no_beat")
TARGETS = {"beat_f": 0.90, "amlt": 0.95, "starts_on_bars": 0.90, "meter": 0.90}
# sound without a beat (speech, applause, noise): no_beat is the share the tracker refuses


def _segments_of(beats: np.ndarray, downbeats: np.ndarray) -> list[tuple[float, float, str]]:
    index = {int(i) for i in np.flatnonzero(np.isin(np.round(beats, 6), np.round(downbeats, 6)))}
    return [(b.start, b.end, "") for b in cut_segments(np.asarray(beats), index, 16)]


def ours(path: Path, truth: Truth, beat_network: Ensemble | None = None, bar_network: Ensemble | None = None,
         wide_beat_network: Ensemble | None = None, bar_phase_network: Ensemble | None = None) -> dict:
    try:
        a = analyze(path, beat_network=beat_network, bar_network=bar_network, wide_beat_network=wide_beat_network,
                    bar_phase_network=bar_phase_network)
    except AnalysisError as error:
        if truth.beats.size == 0:
            return {"no_beat": float("no steady beat" in str(error))}
        return {"error": str(error), **{m: 0.0 for m in METRICS if m != "no_beat"}}
    if truth.beats.size == 0:
        return {"no_beat": 0.0, "tempo_bpm": round(a.tempo_bpm, 1)}
    beats, downbeats = np.array(a.beats), np.array(a.downbeats)
    result = score(truth, beats, downbeats, [(s.start, s.end, s.label) for s in a.segments], a.beats_per_bar)
    result.update({"tempo_bpm": round(a.tempo_bpm, 1), "beats_per_bar": a.beats_per_bar})
    if truth.beats.size >= 2:
        result["error_kind"] = error_kind(truth, beats, downbeats, a.beats_per_bar)
    return result


def error_kinds(rows: list[dict]) -> dict[str, dict[str, float]]:
    """Our songs with a beat by ``score.error_kind``: how many, and the beat F and the segment starts
    on bar lines each kind loses of the mean over all of them (the losses add up to 1 - the mean)."""
    scored = [r["ours"] for r in rows if "error_kind" in r["ours"] or "error" in r["ours"]]
    metrics = ("beat_f", "starts_on_bars")
    counted = {m: max(sum(1 for o in scored if m in o), 1) for m in metrics}
    out = {}
    for kind in (*ERROR_KINDS, "refused"):
        of_kind = [o for o in scored if o.get("error_kind", "refused") == kind]
        if of_kind:
            out[kind] = {"songs": len(of_kind),
                         **{f"{m}_lost": round(sum(1.0 - o[m] for o in of_kind if m in o) / counted[m], 3) for m in metrics}}
    return out


def read_result(parser: argparse.ArgumentParser, option: str, path: Path) -> dict:
    """A result eval_beats.py wrote with --json, or a parser error naming the option, the file and
    what it lacks."""
    try:
        result = json.loads(path.read_text())
        if result["benchmark"] != "beat_evaluation":
            raise ValueError(f"its benchmark is {result['benchmark']!r}")
        if not all(isinstance(row["song"], str) and isinstance(row["ours"], dict) for row in result["rows"]):
            raise ValueError("a row without a song and ours")
        return result
    except (OSError, ValueError, KeyError, TypeError) as error:
        parser.error(f"{option}: {path}: not a result written by eval_beats.py --json ({error})")


def pooled_rows(parser: argparse.ArgumentParser, option: str, paths: list[Path]) -> tuple[list[dict], list[str]]:
    """The rows of the results at ``paths`` (the folds of a cross-validation) as one list, and the
    trackers they score; a parser error when a song is in two of them or they score other trackers."""
    rows: list[dict] = []
    trackers: list[str] | None = None
    for path in paths:
        result = read_result(parser, option, path)
        found = list(result.get("mean", {"ours": {}}))
        if trackers is not None and found != trackers:
            parser.error(f"{option}: {path} scores {', '.join(found)}, the files before it {', '.join(trackers)}: pool the same trackers")
        trackers = found
        seen = {r["song"] for r in rows}
        twice = sorted(seen & {r["song"] for r in result["rows"]})
        if twice:
            parser.error(f"{option}: {path} scores {twice[0]} (and {len(twice) - 1} more) again: pool results of disjoint songs, one a fold")
        rows += result["rows"]
    assert trackers is not None
    return rows, trackers


def read_baseline(parser: argparse.ArgumentParser, paths: list[Path]) -> dict[str, dict]:
    """Ours, song by song, in results eval_beats.py wrote with --json (one, or one a fold)."""
    rows, _ = pooled_rows(parser, "--baseline", paths)
    return {row["song"]: row["ours"] for row in rows}


def compared(rows: list[dict], baseline: dict[str, dict], name: str) -> tuple[list[str], dict]:
    """Ours against the baseline's ours on the songs both scored with a beat: each metric's mean
    difference and its paired bootstrap 95 % interval, as a table and as a result."""
    metrics = [m for m in METRICS if m != "no_beat"]
    common = [r for r in rows if all(m in r["ours"] and m in baseline.get(r["song"], {}) for m in metrics)]
    out: dict = {"baseline": name, "songs": len(common)}
    if not common:
        return [f"ours against {name}: no song with a beat scored in both"], out
    difference = np.array([[r["ours"][m] - baseline[r["song"]][m] for m in metrics] for r in common])
    out["difference"] = paired_differences(difference, metrics)
    out["songs_better"] = dict(zip(metrics, (difference > 0).sum(axis=0).tolist()))
    out["songs_worse"] = dict(zip(metrics, (difference < 0).sum(axis=0).tolist()))
    cells = [f"{difference_text(*out['difference'][m])} ({out['songs_better'][m]} up, {out['songs_worse'][m]} down)" for m in metrics]
    return [f"| ours against {name} | songs | " + " | ".join(metrics) + " |", "|---|---|" + "---|" * len(metrics),
            f"| difference (95 % interval) | {len(common)} | " + " | ".join(cells) + " |"], out


TRACKERS = {  # each peer's beats, bar lines and meter of the song at a path
    "librosa": lambda path, truth: librosa_track(load_audio(path, ANALYSIS_SR), ANALYSIS_SR, truth.beats_per_bar),
    "madmom": lambda path, truth: madmom_track(path),
    "beatnet": lambda path, truth: beatnet_track(path),
}
PEERS = (*TRACKERS, "chance")


def peer(name: str, path: Path, truth: Truth) -> dict:
    if name == "chance":  # beats only, one phase a song (seeded by its name)
        if truth.beats.size < 2:
            return {}
        rng = np.random.default_rng(zlib.crc32(path.stem.encode()))
        return score(truth, chance(truth.beats, rng, float(truth.beats[-1]) + 0.5))
    found = TRACKERS[name](path, truth)
    if truth.beats.size == 0:  # a peer that finds fewer than two beats says there is none
        return {"no_beat": float(len(found["beats"]) < 2)}
    segments = _segments_of(found.get("bar_beats", found["beats"]), found["downbeats"])
    return score(truth, found["beats"], found["downbeats"], segments or None, found["beats_per_bar"])


def _songs(args: argparse.Namespace, scratch: Path) -> list[tuple[str, str, Path, Truth]]:
    if args.part == "own":
        out = []
        for spec in SONGS[:: args.every][: args.limit]:
            midi, truth = build(spec)
            out.append((spec.name, "own", render(midi, scratch / f"{spec.name}.wav"), truth))
        return out
    fold = getattr(args, "fold", None)  # cross-validation: the training songs of one fold
    items = [(item, truth) for item, truth in load(args.corpus, args.part)
             if (not args.validation or is_validation(item.origin))
             and (fold is None or (not is_validation(item.origin) and training_fold(item.origin, args.folds) == fold))][:: args.every][: args.limit]
    songs = [(item.id, item.source, args.corpus / item.audio, truth) for item, truth in items]
    drift = getattr(args, "tempo_drift", None)  # eval_bars has no such option
    return songs if drift is None else [_drifted(song, drift, scratch) for song in songs]


def _drifted(song: tuple[str, str, Path, Truth], drift: tuple[float, float], scratch: Path) -> tuple[str, str, Path, Truth]:
    name, source, path, truth = song
    phase = 2.0 * np.pi * (zlib.crc32(name.encode()) % 1000) / 1000.0
    audio, drifted = TempoDrift(*drift, phase=phase).apply(load_audio(path, ANALYSIS_SR), ANALYSIS_SR, truth)
    out = scratch / f"{name}.flac"
    sf.write(out, audio, ANALYSIS_SR)
    return name, source, out, drifted


def _drift_argument(text: str) -> tuple[float, float]:
    try:
        amplitude, period = (float(x) for x in text.split(","))
        TempoDrift(amplitude, period)
    except ValueError as error:
        raise argparse.ArgumentTypeError(f"expected AMPLITUDE,PERIOD such as 0.03,30 ({error})") from None
    return amplitude, period


@contextmanager
def corpus_songs(parser: argparse.ArgumentParser, args: argparse.Namespace) -> Iterator[list[tuple[str, str, Path, Truth]]]:
    """The songs ``args`` select (own songs rendered into a scratch folder kept while in use), or
    a parser error saying how to build the corpus."""
    with tempfile.TemporaryDirectory() as scratch:
        try:
            songs = _songs(args, Path(scratch))
        except FileNotFoundError as error:
            parser.error(f"--corpus: {error}")
        yield songs


def _means(rows: list[dict], who: str) -> dict:
    return {m: round(float(np.mean([r[who][m] for r in rows if m in r[who]])), 3) for m in METRICS if any(m in r[who] for r in rows)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_song_arguments(parser, part="heldout")
    parser.add_argument("--peers", default="librosa", help="comma-separated: librosa, madmom, beatnet, chance (empty: none)")
    parser.add_argument("--tempo-drift", type=_drift_argument, metavar="A,P",
                        help="lay a tempo drift over each corpus song: up to A of the tempo, over P s")
    parser.add_argument("--beat-model", metavar="FILES",
                        help="ours with these beat network members, comma-separated (default: the shipped ones); without "
                             "--wide-beat-model they also find the beats, as one network for both")
    parser.add_argument("--wide-beat-model", metavar="FILES",
                        help="ours with these wide beat network members (what finds the beats), comma-separated "
                             "(default: the shipped ones)")
    parser.add_argument("--bar-model", metavar="FILES",
                        help="ours with these bar network members, comma-separated (default: the shipped ones)")
    parser.add_argument("--bar-phase-model", metavar="FILES",
                        help="ours with the bar phase decoded from these bar network members, comma-separated, in the "
                             "meter the bar network gives (default: the bar network's own decoding)")
    parser.add_argument("--baseline", type=Path, nargs="+", metavar="JSON",
                        help="a result written with --json (or one a fold): ours against its ours, song by song, with paired "
                             "bootstrap 95 %% intervals")
    parser.add_argument("--pool", type=Path, nargs="+", metavar="JSON",
                        help="instead of scoring: the results of the folds (--json of each) as one, beside --baseline if given")
    add_fold_arguments(parser, "--beat-model trained without them (the bar network stays the shipped one, which learnt them)")
    parser.add_argument("--json", type=Path, help="also write the result here")
    args = parser.parse_args()
    if args.pool:
        rows, trackers = pooled_rows(parser, "--pool", args.pool)
        lines, result = summary(rows, trackers, "pooled", {})
        if args.baseline:
            against, result["against_baseline"] = compared(rows, read_baseline(parser, args.baseline), " ".join(map(str, args.baseline)))
            lines += ["", *against]
        emit(lines, result, args.json)
        return
    check_fold(parser, args)
    if args.fold is not None and args.beat_model is None:
        parser.error("--fold needs --beat-model trained without that fold (scripts/train_beat_network.py --folds N --leave-out K): "
                     "the shipped one learnt its songs")
    peers = parse_peers(parser, args.peers, PEERS)
    beat_network = parse_members(parser, "--beat-model", args.beat_model, outputs=2) if args.beat_model else None
    bar_network = parse_members(parser, "--bar-model", args.bar_model, outputs=1) if args.bar_model else None
    wide_beat_network = parse_members(parser, "--wide-beat-model", args.wide_beat_model, outputs=2) if args.wide_beat_model else None
    bar_phase_network = parse_members(parser, "--bar-phase-model", args.bar_phase_model, outputs=1) if args.bar_phase_model else None
    baseline = read_baseline(parser, args.baseline) if args.baseline else None
    rows, timing = [], {"ours": 0.0, **{p: 0.0 for p in peers}}
    with corpus_songs(parser, args) as songs:
        if baseline is not None and not any(song[0] in baseline for song in songs):
            parser.error(f"--baseline: {' '.join(map(str, args.baseline))}: none of its songs is among the {len(songs)} chosen here "
                         "(a result of another --part, --corpus or --validation?)")
        for name, source, path, truth in songs:
            row = {"song": name, "source": source, "meter_true": truth.beats_per_bar}
            started = time.perf_counter()
            row["ours"] = ours(path, truth, beat_network, bar_network, wide_beat_network, bar_phase_network)
            timing["ours"] += time.perf_counter() - started
            for p in peers:
                started = time.perf_counter()
                row[p] = peer(p, path, truth)
                timing[p] += time.perf_counter() - started
            rows.append(row)
            print(f"{name}: " + " ".join(f"{who} " + (f"F {row[who]['beat_f']:.2f}" if "beat_f" in row[who] else f"no beat {row[who].get('no_beat')}")
                                           for who in ["ours", *peers]), file=sys.stderr, flush=True)
    lines, result = summary(rows, ["ours", *peers], args.part, timing)
    if baseline is not None:
        against, result["against_baseline"] = compared(rows, baseline, " ".join(map(str, args.baseline)))
        lines += ["", *against]
    emit(lines, result, args.json)


def summary(rows: list[dict], who_all: list[str], part: str, timing: dict[str, float]) -> tuple[list[str], dict]:
    """The tables and the result of the scored ``rows`` (one a song) of the trackers ``who_all``."""
    sources = sorted({r["source"] for r in rows})
    result = {"benchmark": "beat_evaluation", "part": part, "songs": len(rows), "targets": TARGETS,
              "mean": {who: _means(rows, who) for who in who_all},
              "by_source": {s: {who: _means([r for r in rows if r["source"] == s], who) for who in who_all} for s in sources},
              "seconds": {k: round(v, 1) for k, v in timing.items()}, "rows": rows}
    lines = ["| tracker | songs | " + " | ".join(METRICS) + " |", "|---|---|" + "---|" * len(METRICS)]
    for who in who_all:
        for s in [*sources, "all"]:
            means = result["mean"][who] if s == "all" else result["by_source"][s][who]
            count = len(rows) if s == "all" else sum(1 for r in rows if r["source"] == s)
            lines.append(f"| {who} ({s}) | {count} | " + " | ".join(f"{means[m]:.2f}" if m in means else "–" for m in METRICS) + " |")
    result["error_kinds"] = error_kinds(rows)
    if result["error_kinds"]:
        lines += ["", "| ours: what went wrong | songs | beat F lost | segment starts lost |", "|---|---|---|---|"]
        lines += [f"| {kind} | {k['songs']} | {k['beat_f_lost']:.3f} | {k['starts_on_bars_lost']:.3f} |" for kind, k in result["error_kinds"].items()]
    return lines, result


if __name__ == "__main__":
    main()

"""The online tracker on the evaluation corpus (music this project did not write), each song
streamed through it block by block (unpaced: the tracker sees exactly what it would in real
time, only sooner). Per song: lock-in (the first final prediction within 50 ms of a true beat,
s after the music starts), beat F-measure of the predictions after lock-in and, of the bar lines
predicted after lock-in, their F-measure against the true ones and whether the meter most often
predicted is the true one (the live dance starts its bars there). Beside it:
madmom's online beat tracker (RNN online + forward DBN: beats only) and BeatNet's (causal CRNN +
particle filter: beats and bar lines) when installed, and chance (a beat grid at the true median
tempo with a random phase, bar lines every true meter's beats from a random one; its meter is
the true one, so not scored). The part's no-beat sounds (speech, applause,
noise) are streamed too: the beats the tracker says they have. Prints a Markdown table and one
JSON line.

``--dance`` dances every song too, as ``dance live`` would (``dance.live.rehearse``: the same
tracker, choreographer and executor without a clock, each block handled ``--handling-ms`` after
its last sample), and scores the motion against the true beats from lock-in on, as the report of
``dance live --reference-beats`` does (``report.against_reference``: bas, hit rate, precision
and their chance levels, the commanded motion beats less the calibrated latency offset); the
commands are played in MuJoCo physics too (``dance.live.played``): the songs the robot falls in.

    .venv/bin/python bench/eval_live.py --corpus corpus --part heldout [--peers madmom,beatnet] [--limit N] [--no-look-back] [--json OUT]
    .venv/bin/python bench/eval_live.py --corpus corpus --part heldout --dance [--every K]
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from peers import beatnet_online, chance, load_madmom, parse_peers  # noqa: E402
from report import emit  # noqa: E402

from motion_library.library import MotionLibrary  # noqa: E402
from music_analyzer.audio import load_audio  # noqa: E402
from music_analyzer.beat_features import SR  # noqa: E402
from music_analyzer.corpus.build import load  # noqa: E402
from music_analyzer.corpus.split import PARTS, is_validation  # noqa: E402
from music_analyzer.corpus.truth import Truth  # noqa: E402
from music_analyzer.live.audio_input import BLOCK  # noqa: E402
from music_analyzer.live.tracker import BeatPrediction, OnlineBeatTracker, final_predictions  # noqa: E402

LOCK_WINDOW = 0.05
DANCE_MEASURES = ("bas", "bas_chance", "hit_rate", "precision", "precision_chance", "density")
TARGETS = {"lock_in_s_median": 5.0, "f_after_lock": 0.80, "lead_ms_min": 100.0}


@dataclass(frozen=True)
class Tracked:
    """What an online tracker said of a song: beats (s), and where it tells bars, bar lines (s) and
    each beat's meter (beats a bar)."""

    beats: np.ndarray
    bar_lines: np.ndarray | None = None
    meters: np.ndarray | None = None


def scored(tracked: Tracked, truth: Truth) -> dict:
    import mir_eval

    predicted = tracked.beats
    near = [t for t in predicted if np.min(np.abs(truth.beats - t)) <= LOCK_WINDOW]
    if not near:
        return {"lock_in_s": None, "f_after_lock": 0.0, "downbeat_f_after_lock": 0.0 if tracked.bar_lines is not None else None,
                "meter": 0.0 if tracked.meters is not None else None}
    lock = float(near[0])
    since = lock - LOCK_WINDOW  # what counts: from the true beat the tracker locked in on
    after = truth.beats[truth.beats >= since]
    f = float(mir_eval.beat.f_measure(after, predicted[predicted >= since])) if after.size else 0.0
    row: dict = {"lock_in_s": round(lock, 3), "f_after_lock": round(f, 3), "downbeat_f_after_lock": None, "meter": None}
    if tracked.bar_lines is not None:
        bar_lines = truth.downbeats[truth.downbeats >= since]
        row["downbeat_f_after_lock"] = round(float(mir_eval.beat.f_measure(bar_lines, tracked.bar_lines[tracked.bar_lines >= since]))
                                             if bar_lines.size else 0.0, 3)
    if tracked.meters is not None:
        meters = tracked.meters[predicted >= since]
        row["meter"] = float(meters.size > 0 and np.bincount(meters).argmax() == truth.beats_per_bar)
    return row


def ours(y: np.ndarray, look_back: bool = True) -> tuple[Tracked, np.ndarray]:
    """The final predictions of the beats it says there are, and their leads (s)."""
    tracker = OnlineBeatTracker(look_back=look_back)
    predictions: list[BeatPrediction] = []
    for first in range(0, y.size, BLOCK):
        predictions += [e for e in tracker.push(y[first: first + BLOCK]) if isinstance(e, BeatPrediction)]
    beats = [b for b in final_predictions(predictions) if b.has_beat]
    tracked = Tracked(np.array([b.time for b in beats]), np.array([b.time for b in beats if b.bar_position == 0]),
                      np.array([b.beats_per_bar for b in beats], dtype=int))
    return tracked, np.array([b.time - b.issued for b in beats])


def chance_with_bars(truth: Truth, rng: np.random.Generator, end: float) -> Tracked:
    beats = chance(truth.beats, rng, end)
    return Tracked(beats, beats[int(rng.integers(truth.beats_per_bar)):: truth.beats_per_bar])  # the true meter: none to score


def false_beats(y: np.ndarray, look_back: bool = True) -> float:
    """Beats a second the tracker says there are in sound without a beat."""
    tracked, _ = ours(y, look_back)
    return tracked.beats.size / (y.size / SR)


def madmom_online(path: Path) -> Tracked:
    load_madmom()
    from madmom.features.beats import DBNBeatTrackingProcessor, RNNBeatProcessor

    activations = RNNBeatProcessor(online=True)(str(path))
    return Tracked(np.asarray(DBNBeatTrackingProcessor(fps=100, online=True)(activations)))


def beatnet_online_bars(path: Path) -> Tracked:
    beats, positions = beatnet_online(path)
    # BeatNet numbers a bar's beats from 1: a beat's meter is the highest number of its bar
    bar = np.cumsum(positions == 1)
    longest = np.zeros(bar.max() + 1 if bar.size else 1, dtype=int)
    np.maximum.at(longest, bar, positions)
    return Tracked(beats, beats[positions == 1], longest[bar])


def danced(y: np.ndarray, truth: Truth, library: MotionLibrary, latency_offset: float, handling: float) -> dict:
    """The live dance of ``y`` (a rehearsal) against the true beats, from lock-in on; None for
    each measure when the dance never locks in."""
    from dance.live import against_truth, played, rehearse
    from motion_library.features import motion_beat_times

    rehearsal = rehearse(y, library, latency_offset=latency_offset, handling=handling)
    beats = np.array([p.time for p in final_predictions(rehearsal.predictions) if p.has_beat])
    commanded = motion_beat_times(rehearsal.times, rehearsal.commanded, library.kinematics)
    dance = against_truth(beats, commanded - latency_offset, truth.beats, commanded)["dance"]
    balance = played(rehearsal, library)
    return {**{m: (round(float(dance[m]), 3) if dance else None) for m in DANCE_MEASURES}, "fell": bool(balance.fell)}


def dance_summary(rows: list[dict]) -> dict:
    scored_rows = [r["dance"] for r in rows if r["dance"]["bas"] is not None]
    means = {m: round(float(np.mean([r[m] for r in scored_rows])), 3) if scored_rows else None for m in DANCE_MEASURES}
    return {"songs": len(rows), "danced_share": round(len(scored_rows) / max(len(rows), 1), 3), **means,
            "fell": sum(1 for r in rows if r["dance"]["fell"])}


def _figure(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


ONLINE_PEERS = {"madmom": madmom_online, "beatnet": beatnet_online_bars}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--corpus", type=Path, default=Path("corpus"))
    parser.add_argument("--part", choices=PARTS, default="heldout")
    parser.add_argument("--validation", action="store_true", help="with --part dev: only its validation seventh")
    parser.add_argument("--peers", default="", help="comma-separated: madmom, beatnet (empty: none)")
    parser.add_argument("--limit", type=int)
    parser.add_argument("--every", type=int, default=1, metavar="K", help="every K-th song only (a sample of every source)")
    parser.add_argument("--no-look-back", dest="look_back", action="store_false",
                        help="the causal network and the forward filter alone (OnlineBeatTracker(look_back=False))")
    parser.add_argument("--dance", action="store_true", help="dance every song as dance live would and score it against the truth")
    parser.add_argument("--handling-ms", type=float, default=None, metavar="MS",
                        help="with --dance: ms from a block's last sample to its events reaching the choreographer "
                             "(default dance.live.HANDLING)")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    peers = parse_peers(parser, args.peers, ONLINE_PEERS)
    if args.handling_ms is not None and not (args.dance and 0.0 <= args.handling_ms <= 1000.0):
        parser.error(f"--handling-ms: expected 0 to 1000 ms with --dance, got {args.handling_ms}"
                     + ("" if args.dance else " without --dance"))
    library, latency_offset, handling = None, 0.0, 0.0
    if args.dance:
        from dance.calibration import read_latency_offset
        from dance.live import HANDLING

        library, latency_offset = MotionLibrary(), read_latency_offset()
        handling = HANDLING if args.handling_ms is None else args.handling_ms / 1000.0
    try:
        everything = load(args.corpus, args.part)
    except FileNotFoundError as error:
        parser.error(f"--corpus: {error}")
    items = [(item, truth) for item, truth in everything
             if truth.beats.size >= 8 and (not args.validation or is_validation(item.origin))][:: args.every][: args.limit]
    no_beat = [item for item, truth in everything if item.source == "nobeat"][:: args.every][: args.limit]
    rng = np.random.default_rng(0)
    rows, leads, seconds, cpu = [], [], 0.0, 0.0
    for item, truth in items:
        path = args.corpus / item.audio
        y = load_audio(path, SR)
        started = time.process_time()
        tracked, lead = ours(y, args.look_back)
        cpu += time.process_time() - started
        seconds += y.size / SR
        leads.append(lead.min() if lead.size else np.nan)
        row = {"song": item.id, "source": item.source, "ours": scored(tracked, truth),
               "chance": scored(chance_with_bars(truth, rng, y.size / SR), truth)}
        for p in peers:
            row[p] = scored(ONLINE_PEERS[p](path), truth)
        if library is not None:
            row["dance"] = danced(y, truth, library, latency_offset, handling)
        rows.append(row)
        print(f"{item.id}: " + " ".join(f"{w} lock {row[w]['lock_in_s']} F {row[w]['f_after_lock']:.2f}"
                                        for w in ["ours", *peers, "chance"]), file=sys.stderr, flush=True)
    who = ["ours", *peers, "chance"]
    false = {item.id: false_beats(load_audio(args.corpus / item.audio, SR), args.look_back) for item in no_beat}

    def summary(selected: list[dict], w: str) -> dict:
        locks = [r[w]["lock_in_s"] for r in selected]
        found = [t for t in locks if t is not None]
        def mean(key: str) -> float | None:
            values = [r[w][key] for r in selected if r[w][key] is not None]
            return round(float(np.mean(values)), 3) if values else None

        return {"lock_in_s_median": round(float(np.median([t if t is not None else np.inf for t in locks])), 2) if locks else None,
                "locked_share": round(len(found) / max(len(locks), 1), 3),
                "f_after_lock": mean("f_after_lock"), "downbeat_f_after_lock": mean("downbeat_f_after_lock"), "meter": mean("meter")}

    sources = sorted({r["source"] for r in rows})
    result = {"benchmark": "live_beat_evaluation", "part": args.part, "songs": len(rows), "targets": TARGETS,
              "mean": {w: summary(rows, w) for w in who},
              "by_source": {s: {w: summary([r for r in rows if r["source"] == s], w) for w in who} for s in sources},
              "lead_ms_min": round(float(np.nanmin(leads)) * 1000, 1) if leads else None,
              "no_beat": {"songs": len(false), "with_any_beat": sum(1 for v in false.values() if v > 0),
                          "beats_per_second_mean": round(float(np.mean(list(false.values()))), 3) if false else None},
              "cpu_share_of_one_core": round(cpu / max(seconds, 1e-9), 3), "rows": rows}
    if library is not None:
        result["dance"] = {"handling_ms": round(handling * 1000, 1), "latency_offset_ms": round(latency_offset * 1000, 1),
                           "mean": dance_summary(rows), "by_source": {s: dance_summary([r for r in rows if r["source"] == s])
                                                                      for s in sources}}
    lines = ["| tracker | songs | lock-in median (s) | locked | beat F after lock-in | downbeat F after lock-in | meter |",
             "|---|---|---|---|---|---|---|"]
    for w in who:
        for s in [*sources, "all"]:
            m = result["mean"][w] if s == "all" else result["by_source"][s][w]
            n = len(rows) if s == "all" else sum(1 for r in rows if r["source"] == s)
            lines.append(f"| {w} ({s}) | {n} | {m['lock_in_s_median']} | {m['locked_share']:.2f} | {m['f_after_lock']:.2f} | "
                         f"{_figure(m['downbeat_f_after_lock'])} | {_figure(m['meter'])} |")
    if library is not None:
        lines += ["", "| live dance against the true beats | songs | danced | true bas | chance | hit rate | precision | chance | "
                      "motion beats a beat | fell (MuJoCo) |", "|---|---|---|---|---|---|---|---|---|---|"]
        for s in [*sources, "all"]:
            m = result["dance"]["mean"] if s == "all" else result["dance"]["by_source"][s]
            lines.append(f"| ours ({s}) | {m['songs']} | {m['danced_share']:.2f} | " + " | ".join(
                _figure(m[k]) for k in DANCE_MEASURES) + f" | {m['fell']} |")
    nb = result["no_beat"]
    lines.append(f"\nno-beat sound (speech, applause, noise): {nb['with_any_beat']} of {nb['songs']} get any beat "
                 f"({nb['beats_per_second_mean']} beats a second on average)")
    emit(lines, result, args.json)


if __name__ == "__main__":
    main()

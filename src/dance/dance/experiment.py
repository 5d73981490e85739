"""The paper's experiment, reproducible by one command (``dance experiment``).

Over a set of songs (default: the bundled song and the ten MIDI songs of the beat-tracking
evaluation, rendered with fluidsynth), our plan against the paper's baselines (``lowest``,
``random``, ``beat-intensity``), and our plan with the motion-capture section offered beside the
library (``ours-with-mocap``; ``mocap_share``: the segments danced to mocap clips): the five criteria of each plan (each
physics-checked: ``replans`` counts the plans a fall sent back) and what MuJoCo measures when
the robot dances it: bas, beat offsets (calibrated latency), falls, limit violations, and how
often repeated music got repeated motion (of the pairs of segments with the same label, the
fraction danced to the same clip). A song with a truth file beside it (same name, ``.beats``,
``.txt`` or ``.json``: the bundled song's, the evaluation songs', every corpus song's) is also
measured against its true beats: bas, its chance level, the median offset and the hit rate.
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from dance.perform import perform_in_sim
from dance_planner.physics_check import plan_standing
from dance_planner.planner import Plan
from dance_planner.problem import CRITERIA
from motion_library.library import LibraryPart, MotionLibrary, section_of
from music_analyzer.analysis import MusicAnalysis, analyze

METHODS = ("ours", "ours-with-mocap", "beat-intensity", "random", "lowest")
MEASURED = ("bas", "beat_offset_median_ms", "beat_offset_p95_ms", "fell", "replans", "limit_violations", "repeated_motion",
            "mocap_share",
            "true_bas", "true_bas_chance", "true_offset_median_ms", "true_hit_rate", "true_precision", "true_precision_chance",
            "true_density")
TRUTH_SUFFIXES = (".beats", ".txt", ".json")


def reference_for(song: Path) -> np.ndarray | None:
    """The true beats of ``song`` from the truth file beside it, if there is one."""
    from music_analyzer.reference import load_reference_beats

    for suffix in TRUTH_SUFFIXES:
        path = song.with_suffix(suffix)
        if path.is_file() and path != song:
            return load_reference_beats(path).beats
    return None


def repeated_motion(plan: Plan) -> float:
    """Of the pairs of same-label segments, the fraction danced to the same clip (1.0 with no pairs)."""
    pairs = [(a, b) for a, b in itertools.combinations(plan.segments, 2) if a.label == b.label]
    return float(np.mean([a.clip == b.clip for a, b in pairs])) if pairs else 1.0


@dataclass
class Row:
    song: str
    method: str
    score: float
    criteria: dict[str, float]
    measured: dict[str, float]


_WITH_MOCAP: dict[int, MotionLibrary] = {}


def _with_mocap(library: MotionLibrary) -> MotionLibrary:
    """``library`` and the bundled mocap section beside it (built once per library)."""
    if id(library) not in _WITH_MOCAP:
        _WITH_MOCAP[id(library)] = MotionLibrary([*library.folders, "mocap"], robot=library.robot)
    return _WITH_MOCAP[id(library)]


def dance_once(analysis: MusicAnalysis, clips: MotionLibrary | LibraryPart, library: MotionLibrary, method: str,
               latency_offset: float, reference: np.ndarray | None, seed: int = 0) -> tuple[Plan, dict[str, float]]:
    """The song planned with ``method`` (``ours*``: our planner; else a baseline) from ``clips``,
    physics-checked and danced in MuJoCo: the plan and its ``MEASURED`` figures (NaN where there is
    nothing to measure at; the ``true_*`` ones against ``reference``, the true beats, if given)."""
    standing = plan_standing(analysis, clips, None, baseline=None if method.startswith("ours") else method, seed=seed,
                             accept_falling=True)
    plan = standing.plan
    report = perform_in_sim(analysis, plan, library, latency_offset=latency_offset, reference_beats=reference).report
    mocap = {e.clip.name for e in clips.entries if section_of(e.clip.source) == "mocap"}
    offsets = report["beat_offset_ms"]
    truth = report["reference"] or {}

    def value(x: float | None) -> float:  # None: nothing to measure at
        return float("nan") if x is None else float(x)

    return plan, {
        "bas": report["bas"], "beat_offset_median_ms": value(offsets["median"]), "beat_offset_p95_ms": value(offsets["p95"]),
        "fell": float(report["fell"]), "limit_violations": float(report["limit_violations"]),
        "repeated_motion": repeated_motion(plan), "replans": float(standing.rounds - 1),
        "mocap_share": float(np.mean([s.clip.split("~")[0] in mocap for s in plan.segments])),
        "true_bas": value(truth.get("bas")),
        "true_bas_chance": value(truth.get("bas_chance")),
        "true_offset_median_ms": value((truth.get("beat_offset_ms") or {}).get("median")),
        "true_hit_rate": value(truth.get("hit_rate")),
        "true_precision": value(truth.get("precision")),
        "true_precision_chance": value(truth.get("precision_chance")),
        "true_density": value(truth.get("density"))}


def run_song(song: Path, library: MotionLibrary, latency_offset: float, seed: int = 0) -> list[Row]:
    analysis = analyze(song)
    reference = reference_for(song)
    rows = []
    sections = {section_of(e.clip.source) for e in library.entries}
    for method in METHODS:
        clips: MotionLibrary | LibraryPart = library
        if method == "ours-with-mocap":
            if "mocap" in sections:
                continue  # the library holds the mocap clips already: the same as ours
            clips = _with_mocap(library)
        plan, measured = dance_once(analysis, clips, library, method, latency_offset, reference, seed)
        rows.append(Row(song.name, method, plan.score, dict(plan.criteria), measured))
    return rows


def evaluation_songs(folder: Path) -> list[Path]:
    """The MIDI songs of music_analyzer.evaluation, rendered with fluidsynth into ``folder``, each
    with its truth beside it (``.beats``)."""
    from music_analyzer.evaluation import SONGS, build, render

    folder.mkdir(parents=True, exist_ok=True)
    songs = []
    for spec in SONGS:
        midi, truth = build(spec)
        songs.append(render(midi, folder / f"{spec.name}.wav"))
        truth.write_beats(folder / f"{spec.name}.beats")
    return songs


CORPUS_SOURCES = ("mma", "folk", "blupi")  # the order a corpus song is taken in


def corpus_songs(folder: Path, count: int, part: str = "heldout") -> list[Path]:
    """``count`` songs of the evaluation corpus's ``part`` (their truth is beside them): its
    sources in turn (MMA grooves, folk tunes, Blupi songs), each source's songs in the corpus's
    order; no-beat sound is not danced."""
    from music_analyzer.corpus.build import load

    by_source: dict[str, list[Path]] = {}
    for item, truth in load(folder, part):
        if truth.beats.size:
            by_source.setdefault(item.source, []).append(folder / item.audio)
    order = [s for s in CORPUS_SOURCES if s in by_source] + sorted(set(by_source) - set(CORPUS_SOURCES))
    in_turn = [song for turn in itertools.zip_longest(*(by_source[s] for s in order)) for song in turn if song is not None]
    return in_turn[:count]


def run(songs: list[Path], library: MotionLibrary, latency_offset: float, cache: Path | None = None,
        progress: Callable[[str], None] | None = None) -> list[Row]:
    """Every song's rows; with ``cache`` (a folder), a song whose file has not changed since its rows
    were written there is not danced again (a long run that stops can resume)."""
    rows: list[Row] = []
    for k, song in enumerate(songs):
        if progress is not None:
            progress(f"song {k + 1}/{len(songs)}: {song.name}")
        saved = cache / f"{song.name}.json" if cache is not None else None
        stamp = [song.stat().st_mtime, song.stat().st_size, latency_offset]
        if saved is not None and saved.is_file():
            data = json.loads(saved.read_text())
            if data["stamp"] == stamp:
                rows += [Row(**r) for r in data["rows"]]
                continue
        mine = run_song(song, library, latency_offset)
        if saved is not None:
            saved.parent.mkdir(parents=True, exist_ok=True)
            saved.write_text(json.dumps({"stamp": stamp, "rows": [r.__dict__ for r in mine]}))
        rows += mine
    return rows


def summary(rows: list[Row]) -> dict[str, dict[str, float]]:
    """Per method, the mean over songs of the score, each criterion and each measurement; and the
    number of songs where ours scores above the method."""
    table: dict[str, dict[str, float]] = {}
    ours = {r.song: r.score for r in rows if r.method == "ours"}
    for method in METHODS:
        mine = [r for r in rows if r.method == method]
        if not mine:
            continue
        entry = {"score": float(np.mean([r.score for r in mine]))}
        entry.update({c: float(np.mean([r.criteria[c] for r in mine])) for c in CRITERIA})
        entry.update({m: float(np.nanmean([r.measured[m] for r in mine])) for m in MEASURED})
        entry["songs"] = float(len(mine))
        entry["ours_above"] = float(sum(ours[r.song] > r.score + 1e-9 for r in mine))
        table[method] = entry
    return table


def markdown(table: dict[str, dict[str, float]]) -> str:
    columns = ["score", *CRITERIA, *MEASURED]
    lines = ["| method | " + " | ".join(columns) + " | ours above (songs) |", "|---" * (len(columns) + 2) + "|"]
    for method, entry in table.items():
        cells = ["–" if np.isnan(entry[c]) else f"{entry[c]:.1f}" if c.endswith("_ms") else f"{entry[c]:.2f}" for c in columns]
        ours_above = "–" if method == "ours" else f"{entry['ours_above']:.0f}/{entry['songs']:.0f}"
        lines.append(f"| {method} | " + " | ".join(cells) + f" | {ours_above} |")
    return "\n".join(lines) + "\n"


def write(rows: list[Row], folder: Path) -> dict[str, Any]:
    table = summary(rows)
    result = {"methods": list(table), "criteria": list(CRITERIA), "measured": list(MEASURED),
              "summary": table, "rows": [r.__dict__ for r in rows]}
    (folder / "experiment.json").write_text(json.dumps(result, indent=1).replace("NaN", "null") + "\n")
    (folder / "experiment.md").write_text(markdown(table))
    plot(table, folder / "experiment.png")
    return result


def plot(table: dict[str, dict[str, float]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 3.6))
    x = np.arange(len(CRITERIA) + 1)
    width = 0.8 / len(table)
    for k, (method, entry) in enumerate(table.items()):
        axes[0].bar(x + k * width, [entry[c] for c in CRITERIA] + [entry["score"] / len(CRITERIA)], width, label=method)
    axes[0].set_xticks(x + 0.4 - width / 2, [*CRITERIA, "E / 5"])
    axes[0].set_ylabel("mean over songs")
    axes[0].set_title("planned: criteria")
    measured = ["bas", "repeated_motion"]
    for k, (method, entry) in enumerate(table.items()):
        axes[1].bar(np.arange(len(measured)) + k * width, [entry[m] for m in measured], width, label=method)
    axes[1].set_xticks(np.arange(len(measured)) + 0.4 - width / 2, measured)
    axes[1].set_title("danced in MuJoCo")
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)

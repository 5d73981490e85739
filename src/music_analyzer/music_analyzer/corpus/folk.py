"""Folk dance tunes from the music21 corpus (PyPI ``music21``): Ryan's Mammoth Collection (1883),
O'Neill's Music of Ireland (1850), the Nottingham folk-music database and the Essen folksong
collection. Jigs in 6/8, slip jigs in 9/8, reels and hornpipes in 2/4 and 2/2, waltzes in 3/4:
melodies alone, with no drums and no chords, the hard case for a beat tracker.

A tune is read from its ABC or kern source, its repeats expanded as a player takes them, and
written as MIDI at a tempo drawn for its meter; the truth is its bar lines and the notated beat
grid.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pretty_midi

from music_analyzer.corpus.truth import Truth

TUNES_PER_FILE = 8  # the most tunes the corpus reads from one file (an opus holds dozens)
COLLECTIONS = ("ryansMammoth", "oneills1850", "nottingham-dataset", "essenFolksong")
PROGRAMS = (40, 73, 21, 0, 78, 46, 24, 71, 105, 22, 68, 41, 110, 11)  # fiddle, flute, accordion, piano, whistle, harp, ...
MIN_BARS, MAX_BARS = 12, 64


Bar = tuple[float, float, int]  # (offset, duration, notated beats), in quarter notes
Note = tuple[float, float, int]  # (offset, duration, MIDI pitch), in quarter notes


@dataclass(frozen=True)
class Tune:
    """One tune of a collection: ``origin`` names the file and its index in it."""

    origin: str
    collection: str
    notes: tuple[Note, ...]
    bars: tuple[Bar, ...]  # every bar
    beat_length: float  # quarter notes in one notated beat
    beats_per_bar: int
    meter: str


def tune_paths() -> list[Path]:
    from music21 import corpus

    return sorted(Path(str(p)) for p in corpus.getPaths() if any(f"/{c}/" in str(p) for c in COLLECTIONS))


def _beat_length(numerator: int, denominator: int) -> tuple[float, int] | None:
    """(quarter notes a beat, beats a bar) of a time signature, or None for the ones we skip."""
    if denominator == 8 and numerator in (6, 9, 12):
        return 1.5, numerator // 3
    if denominator == 4 and numerator in (2, 3, 4, 5, 6):
        return 1.0, numerator
    if denominator == 2 and numerator in (2, 3, 4):
        return 2.0, numerator
    return None


def _is_whole(bar: Bar, bar_length: float) -> bool:
    return abs(bar[1] - bar_length) < 1e-6


def as_played(bars: list[Bar], notes: list[Note], bar_length: float, beat_length: float) -> tuple[list[Bar], list[Note]]:
    """The tune with its repeats as a player takes them. Expanded by music21, a section's repeat
    may leave out the pickup that completes its short last bar, or play the pickup again after a
    full last bar: the bar lines after it then move off the grid of the bars before (a beat cut
    short, about one tune in seven). A stretch of short bars between two full bars that does not
    add up to whole bars is made whole: the time it lacks is a rest at its end, the time it has
    over is taken from just before its last bar (the pickup played over the end of the bar before
    it). The tune's first and last bars stay as written."""
    bars, notes = list(bars), list(notes)
    beats = int(round(bar_length / beat_length))

    runs, k = [], 0
    while k < len(bars):
        if _is_whole(bars[k], bar_length):
            k += 1
            continue
        end = k
        while end + 1 < len(bars) and not _is_whole(bars[end + 1], bar_length):
            end += 1
        if k > 0 and end < len(bars) - 1:
            runs.append((k, end))
        k = end + 1
    for first, last in reversed(runs):  # each edit moves only what comes after it
        total = sum(b[1] for b in bars[first: last + 1])
        over = total % bar_length
        if over < 1e-6 or bar_length - over < 1e-6:
            continue
        start = bars[first][0]
        if over < bar_length / 2:
            cut_to, cut_from = bars[last][0] - over, bars[last][0]
            kept = []
            for offset, duration, pitch in notes:
                if offset >= cut_from:
                    kept.append((offset - over, duration, pitch))
                elif offset < cut_to:
                    kept.append((offset, min(duration, cut_to - offset), pitch))
            notes = kept
            start = start - over if start >= cut_from else min(start, cut_to)
            shift, whole = -over, total - over
        else:
            at = bars[last][0] + bars[last][1]
            notes = [(o + (bar_length - over) if o >= at else o, d, p) for o, d, p in notes]
            shift, whole = bar_length - over, total + bar_length - over
        count = int(round(whole / bar_length))
        bars = bars[:first] + [(start + bar_length * n, bar_length, beats) for n in range(count)] + \
            [(o + shift, d, b) for o, d, b in bars[last + 1:]]
    return bars, notes


def read_tunes(path: Path, limit: int = TUNES_PER_FILE) -> list[Tune]:
    """Up to ``limit`` tunes of one corpus file (an opus holds many); tunes whose meter changes,
    or is not one a dancer counts (5/8, 7/8), are left out."""
    from music21 import converter, meter, note, stream

    try:
        parsed = converter.parse(str(path))
    except Exception:  # noqa: BLE001 - a corpus file music21 cannot read is skipped, not fatal
        return []
    scores = list(parsed.scores) if isinstance(parsed, stream.Opus) else [parsed]
    collection = next((c for c in COLLECTIONS if f"/{c}/" in str(path)), "music21")
    tunes = []
    for index, score in enumerate(scores[:limit]):
        signatures = {ts.ratioString for ts in score.recurse().getElementsByClass(meter.TimeSignature)}
        if len(signatures) != 1:
            continue
        numerator, denominator = (int(v) for v in next(iter(signatures)).split("/"))
        grid = _beat_length(numerator, denominator)
        if grid is None:
            continue
        try:
            expanded = score.expandRepeats()
        except Exception:  # noqa: BLE001 - inconsistent repeat marks: the tune as written
            expanded = score
        part = expanded.parts[0] if isinstance(expanded, stream.Score) and expanded.parts else expanded
        measures = list(part.getElementsByClass(stream.Measure))
        if not MIN_BARS <= len(measures) <= 4 * MAX_BARS:
            continue
        bar_length = numerator * 4.0 / denominator
        bars, notes = [], []
        for measure in measures:
            offset, length = float(measure.offset), float(measure.duration.quarterLength)
            bars.append((offset, length, int(round(length / grid[0]))))
            for element in measure.notesAndRests:
                if isinstance(element, note.Note) and element.duration.quarterLength > 0:
                    notes.append((offset + float(element.offset), float(element.duration.quarterLength), int(element.pitch.midi)))
        bars, notes = as_played(bars, notes, bar_length, grid[0])
        full = [b for b in bars if _is_whole(b, bar_length)]
        if len(full) < MIN_BARS or len(notes) < 16:
            continue
        tunes.append(Tune(origin=f"{collection}/{path.name}#{index}", collection=collection, notes=tuple(notes),
                          bars=tuple(bars), beat_length=grid[0], beats_per_bar=grid[1], meter=f"{numerator}/{denominator}"))
    return tunes


def beat_tempo_range(tune: Tune) -> tuple[float, float]:
    """A tempo range (BPM of the notated beat) a dance band would play the tune in."""
    if tune.beat_length == 1.5:
        return (95.0, 125.0) if tune.beats_per_bar == 2 else (100.0, 130.0)
    if tune.beat_length == 2.0:
        return 80.0, 112.0
    if tune.beats_per_bar == 3:
        return 100.0, 180.0
    if tune.beats_per_bar == 2:
        return 90.0, 132.0
    return 80.0, 140.0


def to_midi(tune: Tune, rng: random.Random) -> tuple[pretty_midi.PrettyMIDI, Truth]:
    """The tune at a tempo from its range (up to MAX_BARS bars, whole bars), on one melody instrument."""
    beat_bpm = rng.uniform(*beat_tempo_range(tune))
    seconds_per_quarter = 60.0 / beat_bpm / tune.beat_length
    bars = tune.bars[:MAX_BARS]
    end_ql = bars[-1][0] + bars[-1][1]
    midi = pretty_midi.PrettyMIDI(initial_tempo=60.0 / seconds_per_quarter)
    instrument = pretty_midi.Instrument(program=rng.choice(PROGRAMS), name="melody")
    for offset, length, pitch in tune.notes:
        if offset >= end_ql:
            break
        start = offset * seconds_per_quarter
        instrument.notes.append(pretty_midi.Note(velocity=int(np.clip(rng.gauss(88, 6), 60, 120)), pitch=pitch,
                                                 start=start, end=start + 0.95 * min(length, end_ql - offset) * seconds_per_quarter))
    midi.instruments = [instrument]
    first_full = next(i for i, b in enumerate(bars) if b[2] == tune.beats_per_bar)
    bar_length = max(b[1] for b in bars)
    # a bar shorter than half a bar is a pickup after a repeat: the bar line is the next one
    downbeats = np.array([b[0] for b in bars[first_full:] if b[1] >= bar_length / 2]) * seconds_per_quarter
    beat = tune.beat_length * seconds_per_quarter
    pickup = bars[first_full][0] * seconds_per_quarter
    beats = list(np.arange(pickup - beat, -1e-6, -beat)[::-1])
    for offset, length, _ in bars[first_full:]:
        start, end = offset * seconds_per_quarter, (offset + length) * seconds_per_quarter
        # a bar line restarts the grid; a pickup after a repeat (the rest of the short bar before
        # it) goes on with the grid of that bar, so that no beat falls between two beats
        t = start if length >= bar_length / 2 or not beats else beats[-1] + beat
        while t < end - 1e-6:
            beats.append(t)
            t += beat
    return midi, Truth(beats=np.asarray(beats), downbeats=downbeats, beats_per_bar=tune.beats_per_bar,
                       sections=[(0.0, end_ql * seconds_per_quarter, "A")])

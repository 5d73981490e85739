"""Songs from MMA, the Musical MIDI Accompaniment generator (Debian package ``mma``).

MMA's libraries hold about two thousand grooves written by its authors: rock, swing, bossa
nova, cha-cha, tango, waltzes, 6/8 marches, polkas, funk, ballads. A song here is a chord
chart (sections of random diatonic progressions in a random key) played with one groove
file's grooves: an intro, a main groove, its sustained or busier variants for the other
sections, sometimes an automatic melody (an MMA "Aria" track), and an ending. MMA writes the
MIDI file; the truth comes from its tick grid: MMA's beat is one MIDI quarter note
(``Time N`` of them a bar), and in 6/8 grooves written as ``Time 6`` the notated beat is
three of them.
"""

from __future__ import annotations

import random
import re
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pretty_midi

from music_analyzer.corpus.truth import Truth

LIBRARY = Path("/usr/share/mma/lib")
LIBRARIES = ("stdlib", "yamaha", "casio", "kara", "pflib", "alexis", "zoom")
SCALE = (0, 2, 4, 5, 7, 9, 11)
QUALITY = ("", "m", "m", "", "", "m", "m7b5")  # triads on the degrees of a major scale
ROOTS = ("C", "Db", "D", "Eb", "E", "F", "Gb", "G", "Ab", "A", "Bb", "B")
PROGRESSIONS = ((1, 5, 6, 4), (1, 4, 5, 1), (6, 4, 1, 5), (2, 5, 1, 1), (1, 6, 2, 5), (1, 4, 1, 5),
                (4, 5, 3, 6), (1, 3, 4, 5), (6, 2, 5, 1), (1, 1, 4, 4), (5, 4, 1, 1), (1, 7, 6, 5))
BLUES = (1, 1, 1, 1, 4, 4, 1, 1, 5, 4, 1, 5)
MELODY_VOICES = ("Flute", "Clarinet", "Violin", "TenorSax", "Trumpet", "Oboe", "JazzGuitar", "Vibraphone",
                 "Piano1", "Harmonica", "Accordion", "SquareWave", "Marimba", "Whistle")


@dataclass(frozen=True)
class GrooveFile:
    """One groove file of an MMA library and what its header says about its meter."""

    path: Path
    name: str  # library/file, e.g. "stdlib/waltz"
    mma_beats_per_bar: int  # MMA's Time
    beats_per_bar: int  # notated beats a bar
    mma_beats_per_beat: int  # MMA beats (MIDI quarters) in one notated beat
    meter: str  # the time signature, e.g. "6/8"
    main: tuple[str, ...]  # grooves for the body of a song
    intros: tuple[str, ...]
    endings: tuple[str, ...]
    doc: str


def _meter(time: str, timesig: str) -> tuple[int, int, int, str] | None:
    """(MMA beats a bar, notated beats a bar, MMA beats a notated beat, time signature), or None
    when ambiguous."""
    if not time.isdigit():
        return None
    n = int(time)
    sig = tuple(int(v) for v in re.findall(r"\d+", timesig)[:2]) if timesig else (n, 4)
    if sig == (6, 8) and n == 6:
        return 6, 2, 3, "6/8"
    if sig == (6, 8) and n == 2:
        return 2, 2, 1, "6/8"
    if n == 3 and sig[0] in (3, 4) and sig[1] == 4:  # a waltz groove in a 4/4-signed file is still three a bar
        return 3, 3, 1, "3/4"
    if n in (2, 4, 5) and sig == (n, 4):
        return n, n, 1, f"{n}/4"
    return None


def catalog(library: Path = LIBRARY) -> list[GrooveFile]:
    """Every groove file of the installed MMA libraries whose meter is unambiguous."""
    files = []
    for lib in LIBRARIES:
        for path in sorted((library / lib).glob("*.mma")):
            text = path.read_text(errors="replace")
            time = re.search(r"^\s*Time\s+(\S+)", text, re.MULTILINE | re.IGNORECASE)
            timesig = re.search(r"^\s*TimeSig\s+([^\n/]*(?:/\s*\d+)?)", text, re.MULTILINE | re.IGNORECASE)
            meter = _meter(time.group(1) if time else "4", timesig.group(1) if timesig else "")
            grooves = re.findall(r"^\s*DefGroove\s+(\S+)", text, re.MULTILINE | re.IGNORECASE)
            if meter is None or not grooves:
                continue
            lower = [g.lower() for g in grooves]
            intros = tuple(g for g, low in zip(grooves, lower) if "intro" in low)
            endings = tuple(g for g, low in zip(grooves, lower) if low.endswith("end") or "ending" in low or re.search(r"end[a-z0-9]?$", low))
            skip = ("fill", "metronome", "break", "intro", "end", "count")
            main = tuple(g for g, low in zip(grooves, lower) if not any(s in low for s in skip))
            if not main:
                continue
            doc = re.search(r"Begin Doc(.*?)End", text, re.DOTALL | re.IGNORECASE)
            files.append(GrooveFile(path=path, name=f"{lib}/{path.stem}", mma_beats_per_bar=meter[0], beats_per_bar=meter[1],
                                    mma_beats_per_beat=meter[2], meter=meter[3], main=main, intros=intros, endings=endings,
                                    doc=" ".join((doc.group(1) if doc else "").split())))
    return files


def beat_tempo_range(groove: GrooveFile) -> tuple[float, float]:
    """A plausible range of the notated beat's tempo (BPM) for the groove, from its name."""
    name = groove.name.split("/")[1].lower()
    if groove.mma_beats_per_beat == 3:
        return (40.0, 75.0) if "ballad" in name else (55.0, 95.0)
    if any(k in name for k in ("slow", "ballad", "lullaby", "hymn", "spiritual", "bolero", "blues")) and "fast" not in name:
        return 60.0, 96.0
    if any(k in name for k in ("fast", "quick", "jive", "bluegrass", "dixie", "charleston", "ska", "bebop", "polka", "twist", "samba", "merengue")):
        return 132.0, 210.0
    if groove.beats_per_bar == 3:
        return (150.0, 200.0) if "viene" in name else (96.0, 170.0)
    return 84.0, 150.0


def _chord(key: int, degree: int, seventh: bool) -> str:
    root = ROOTS[(key + SCALE[degree - 1]) % 12]
    quality = QUALITY[degree - 1]
    if seventh and quality in ("", "m"):
        quality = {"": "7" if degree == 5 else "M7", "m": "m7"}[quality]
    return root + quality


def _section_bars(groove: GrooveFile, key: int, bars: int, rng: random.Random) -> list[str]:
    blues = "blues" in groove.name
    progression = BLUES if blues else rng.choice(PROGRESSIONS)
    seventh = rng.random() < 0.4
    lines = []
    for bar in range(bars):
        degree = progression[bar % len(progression)]
        chord = _chord(key, degree, seventh)
        if groove.mma_beats_per_bar == 4 and not blues and rng.random() < 0.2:  # two chords in the bar
            second = _chord(key, progression[(bar + 1) % len(progression)], seventh)
            lines.append(f"{chord} / {second} /")
        else:
            lines.append(chord)
    return lines


@dataclass
class MmaSong:
    chart: str
    sections: list[tuple[int, int, str]]  # (first bar, bars, label)
    groove: GrooveFile
    beat_bpm: float


def compose(groove: GrooveFile, rng: random.Random, tempo_change: bool = False) -> MmaSong:
    """A chord chart for ``groove``: intro, three to five sections from A, B, C, an ending."""
    beat_bpm = rng.uniform(*beat_tempo_range(groove))
    mma_tempo = beat_bpm * groove.mma_beats_per_beat
    key = rng.randrange(12)
    form = rng.choice(("ABAB", "AABA", "ABAC", "ABCA", "AAB", "ABA", "ABACA"))
    bars_per_section = 8 if groove.beats_per_bar >= 3 else 8 * rng.choice((1, 2))
    body = {label: _section_bars(groove, key if label != "C" else (key + 5) % 12, bars_per_section, rng) for label in "ABC"}
    main = list(groove.main)
    rng.shuffle(main)
    grooves = {"A": main[0], "B": main[1 % len(main)], "C": main[2 % len(main)]}
    lines = [f"// {groove.name}, key {ROOTS[key]}, form {form}", f"Use {groove.path.with_suffix('')}",
             f"Tempo {mma_tempo:.2f}", "KeySig C"]
    aria = []
    if rng.random() < 0.6:  # defined after the first groove: a groove sets the Time the sequence is counted in
        voice = rng.choice(MELODY_VOICES)
        aria = ["Begin Aria", f" Voice {voice}", " Volume mf", " Octave 5", " Range 1.5", " ScaleType Chord",
                " Direction 1 1 -1 2 -1 r", " Rtime 8", " Rvolume 15", " Rskip 15",
                " Sequence " + _aria_sequence(groove.mma_beats_per_bar, rng), "End"]
    sections: list[tuple[int, int, str]] = []
    bar = 0
    if groove.intros and rng.random() < 0.7:
        lines.append(f"Groove {rng.choice(groove.intros)}")
        intro = rng.choice((2, 4))
        lines += [_chord(key, 1, False) if i < intro - 1 else _chord(key, 5, False) for i in range(intro)]
        sections.append((bar, intro, "I"))
        bar += intro
    for i, label in enumerate(form):
        lines.append(f"Groove {grooves[label]}")
        if tempo_change and i == len(form) // 2:
            lines.append(f"Tempo {mma_tempo * rng.choice((0.88, 0.92, 1.08, 1.12)):.2f} {rng.choice((2, 4, 8))}")
        lines += body[label]
        sections.append((bar, bars_per_section, label))
        bar += bars_per_section
    if groove.endings and rng.random() < 0.7:
        lines.append(f"Groove {rng.choice(groove.endings)}")
        lines += [_chord(key, 5, False), _chord(key, 1, False)]
        sections.append((bar, 2, "E"))
        bar += 2
    at = next(i for i, line in enumerate(lines) if line.startswith("Groove"))
    lines[at + 1: at + 1] = aria
    lines.insert(1, f"RndSeed {rng.randrange(1 << 31)}")  # MMA's own humanising (RTime, RSkip) from rng, not the clock
    numbered = []
    count = 1
    for line in lines:
        if line.startswith(("//", "RndSeed", "Use", "Tempo", "KeySig", "Groove", "Begin", " ", "End")):
            numbered.append(line)
        else:
            numbered.append(f"{count} {line}")
            count += 1
    return MmaSong(chart="\n".join(numbered) + "\n", sections=sections, groove=groove, beat_bpm=beat_bpm)


def _aria_sequence(beats: int, rng: random.Random) -> str:
    patterns = []
    for _ in range(2):
        if rng.random() < 0.5:
            patterns.append("{" + "; ".join(f"{b} 4 {rng.randint(70, 95)}" for b in range(1, beats + 1)) + "}")
        else:
            patterns.append("{" + "; ".join(f"{b + h} 8 {rng.randint(65, 95)}" for b in range(1, beats + 1) for h in (0, 0.5)) + "}")
    return " ".join(patterns)


def render_midi(song: MmaSong, midi_path: Path) -> Truth:
    """Run MMA on the chart; the truth from the MIDI file's tick grid."""
    mma = shutil.which("mma")
    if mma is None:
        raise FileNotFoundError("mma is not installed (Debian package mma)")
    chart = midi_path.with_suffix(".mma")
    chart.write_text(song.chart)
    result = subprocess.run([mma, str(chart), "-f", str(midi_path)], capture_output=True, text=True, check=False)
    if result.returncode != 0 or not midi_path.is_file():
        raise RuntimeError(f"mma failed on the chart of {song.groove.name}: {result.stdout[-300:]} {result.stderr[-300:]}")
    midi = pretty_midi.PrettyMIDI(str(midi_path))
    groove = song.groove
    total_bars = sum(bars for _, bars, _ in song.sections)
    per_beat = groove.mma_beats_per_beat * midi.resolution
    per_bar = groove.mma_beats_per_bar * midi.resolution
    beat_ticks = np.arange(0, total_bars * per_bar + 1, per_beat)
    beats = np.array([midi.tick_to_time(int(t)) for t in beat_ticks])
    downbeats = np.array([midi.tick_to_time(int(b * per_bar)) for b in range(total_bars + 1)])
    sections = [(float(downbeats[first]), float(downbeats[first + bars]), label) for first, bars, label in song.sections]
    end = max(float(downbeats[-1]), 0.0)
    return Truth(beats=beats[beats < end - 1e-6], downbeats=downbeats[:-1], beats_per_bar=groove.beats_per_bar, sections=sections)

"""The beat, downbeat and structure evaluation set: MIDI songs with exact ground truth, rendered
with real instrument sounds (fluidsynth and a General MIDI soundfont), scored with mir_eval.

Each song is built on a beat grid we compute (tempo, meter, swing, ramps, pickups), so its beat,
bar and section times are exact; the MIDI notes are placed on that grid. The reference beats are
the notated ones, as in the evaluation corpus (corpus/truth.py): in 6/8 the dotted quarter.
These songs are the project's own, regression tests of the tracker; the measure is the corpus.
"""

from __future__ import annotations

import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pretty_midi

from music_analyzer.corpus.score import score  # noqa: F401 - the evaluation's scoring, used with build()
from music_analyzer.corpus.truth import Truth

SOUNDFONTS = ("/usr/share/sounds/sf2/FluidR3_GM.sf2", "/usr/share/sounds/sf2/default-GM.sf2")
KICK, SNARE, HAT, OPEN_HAT, CRASH = 36, 38, 42, 46, 49
PROGRESSION = {"A": (0, 9, 5, 7), "B": (5, 7, 0, 0), "C": (0, 8, 3, 7)}  # chord roots per bar, semitones over the key
PARTS = {  # label: (chord program, lead program or None, key root, busy drums)
    "A": (0, None, 48, False),    # acoustic piano, C
    "B": (48, 80, 53, True),      # strings and a square lead, F, busier drums
    "C": (25, 73, 57, False),     # nylon guitar and flute, A minor, half-time
}


@dataclass(frozen=True)
class SongSpec:
    name: str
    bpm: float  # notated beats per minute (for 6/8: eighth notes)
    beats_per_bar: int = 4
    sections: str = "ABAB"
    bars_per_section: int = 4
    end_bpm: float | None = None  # a gradual tempo change to this
    swing: float = 0.0  # 0 straight, 1/3 triplet swing of the eighths
    syncopated: bool = False
    intro_bars: int = 0  # bars of pads without drums before the first section
    pickup_beats: int = 0  # beats before the first bar line
    compound: bool = False  # 6/8: the beat is three eighths


SONGS = (
    SongSpec("pop_120", 120, sections="ABACAB"),
    SongSpec("ballad_70", 70, sections="ABAB"),
    SongSpec("fast_176", 176, sections="ABAB", bars_per_section=8),
    SongSpec("swing_108", 108, swing=1 / 3, sections="ABAB"),
    SongSpec("waltz_3_4", 138, beats_per_bar=3, bars_per_section=6, sections="ABAB"),
    SongSpec("jig_6_8", 204, beats_per_bar=6, compound=True, bars_per_section=8, sections="ABAB"),
    SongSpec("five_4", 116, beats_per_bar=5, sections="ABAB"),
    SongSpec("ramp_96_128", 96, end_bpm=128, sections="ABABAB"),
    SongSpec("syncopated_100", 100, syncopated=True, sections="ABAB"),
    SongSpec("intro_pickup_104", 104, intro_bars=2, pickup_beats=1, sections="ABAB"),
)


def _grid(spec: SongSpec) -> tuple[np.ndarray, int]:
    """Times of every notated beat, and the index of the first bar line."""
    bars = spec.intro_bars + len(spec.sections) * spec.bars_per_section + 1
    count = spec.pickup_beats + bars * spec.beats_per_bar
    start, end = spec.bpm, spec.end_bpm or spec.bpm
    tempo = np.linspace(start, end, count)
    times = np.concatenate([[1.0], 1.0 + np.cumsum(60.0 / tempo[:-1])])
    return times, spec.pickup_beats


def build(spec: SongSpec) -> tuple[pretty_midi.PrettyMIDI, Truth]:
    notated, first_bar = _grid(spec)
    step = 3 if spec.compound else 1  # the beat in notated units
    per_bar = spec.beats_per_bar
    midi = pretty_midi.PrettyMIDI(initial_tempo=120)
    drums = pretty_midi.Instrument(program=0, is_drum=True, name="drums")
    bass = pretty_midi.Instrument(program=33, name="bass")
    pads = {label: pretty_midi.Instrument(program=PARTS[label][0], name=f"chords {label}") for label in PARTS}
    leads = {label: pretty_midi.Instrument(program=PARTS[label][1] or 0, name=f"lead {label}") for label in PARTS}

    def note(instrument: pretty_midi.Instrument, pitch: int, start: float, length: float, velocity: int) -> None:
        instrument.notes.append(pretty_midi.Note(velocity=velocity, pitch=pitch, start=start, end=start + length))

    sections: list[tuple[float, float, str]] = []
    intro_end = first_bar + spec.intro_bars * per_bar
    for b in range(first_bar - spec.pickup_beats, len(notated) - 1):
        t, period = notated[b], notated[b + 1] - notated[b]
        in_bar = (b - first_bar) % per_bar
        section_index = (b - intro_end) // (spec.bars_per_section * per_bar) if b >= intro_end else -1
        label = spec.sections[section_index] if 0 <= section_index < len(spec.sections) else "A"
        program, lead, key, busy = PARTS[label]
        bar = (b - first_bar) // per_bar
        root = key + PROGRESSION[label][bar % 4]
        if b < first_bar:  # pickup: a lead note
            note(leads["A"], root + 24, t, period * 0.9, 90)
            continue
        if b == intro_end + max(section_index, 0) * spec.bars_per_section * per_bar and 0 <= section_index < len(spec.sections):
            sections.append((t, 0.0, label))
        if in_bar == 0:
            for pitch in (root, root + (3 if label == "C" else 4), root + 7):
                note(pads[label], pitch + 12, t, period * per_bar * 0.95, 70)
        if section_index < 0 or section_index >= len(spec.sections):
            continue  # intro and the closing bar: pads only
        beat_start = in_bar % step == 0
        strong = in_bar == 0 or (per_bar == 4 and in_bar == 2) or (spec.compound and in_bar == 3) or (per_bar == 5 and in_bar == 3)
        if label == "C" and not spec.compound:
            if in_bar == 0:
                note(drums, KICK, t, 0.1, 110)
            if per_bar >= 4 and in_bar == 2:
                note(drums, SNARE, t, 0.1, 95)
        elif spec.syncopated:
            if in_bar in (0, 3) or (in_bar == 1 and b % 2):
                note(drums, KICK, t if in_bar != 1 else t + period / 2, 0.1, 105)
            if in_bar in (1, 3):
                note(drums, SNARE, t, 0.1, 90)
            note(bass, root - 12, t + period / 2, period * 0.4, 95)
        else:
            if strong:
                note(drums, KICK, t, 0.1, 110)
            elif beat_start and not spec.compound:
                note(drums, SNARE, t, 0.1, 95)
            if spec.compound and in_bar in (1, 4):
                note(drums, SNARE, t, 0.08, 60)
        if in_bar == 0 and b == intro_end + section_index * spec.bars_per_section * per_bar:
            note(drums, CRASH, t, 0.3, 90)
        offbeat = period * (0.5 + spec.swing / 2 if spec.swing else 0.5)
        if not spec.compound:
            note(drums, HAT, t, 0.05, 70)
            note(drums, OPEN_HAT if busy else HAT, t + offbeat, 0.05, 60)
        else:
            note(drums, HAT, t, 0.05, 65)
        if not spec.syncopated and beat_start:
            note(bass, root - 12 + (7 if in_bar == per_bar // 2 and per_bar > 3 else 0), t, period * step * 0.8, 100)
        if lead:
            note(leads[label], root + 24 + [0, 4, 7, 9, 7, 4][b % 6], t, period * 0.45, 85)
    bar_lines = notated[first_bar::per_bar]
    beat_level = notated[first_bar - spec.pickup_beats :: step] if spec.compound else notated[first_bar - spec.pickup_beats:]
    ends = [s[0] for s in sections[1:]] + [bar_lines[-1]]
    truth = Truth(beats=beat_level[beat_level <= bar_lines[-1] + 1e-9], downbeats=bar_lines,
                  beats_per_bar=per_bar // step, sections=[(s[0], e, s[2]) for s, e in zip(sections, ends)])
    midi.instruments = [drums, bass, *pads.values(), *[leads[k] for k in PARTS if PARTS[k][1]]]
    return midi, truth


def soundfont() -> str:
    for path in SOUNDFONTS:
        if Path(path).is_file():
            return path
    raise FileNotFoundError(f"no General MIDI soundfont at {', '.join(SOUNDFONTS)} (Debian package fluid-soundfont-gm)")


def render(midi: pretty_midi.PrettyMIDI, wav: Path, sr: int = 22050) -> Path:
    fluidsynth = shutil.which("fluidsynth")
    if fluidsynth is None:
        raise FileNotFoundError("fluidsynth is not installed (Debian package fluidsynth)")
    mid = wav.with_suffix(".mid")
    midi.write(str(mid))
    subprocess.run([fluidsynth, "-ni", "-q", "-g", "0.6", "-r", str(sr), "-F", str(wav), soundfont(), str(mid)],
                   check=True, capture_output=True)
    return wav

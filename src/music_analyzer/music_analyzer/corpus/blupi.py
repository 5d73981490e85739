"""Excerpts of the Planet Blupi game music (Debian ``planetblupi-music-midi``, GPL-3+, by Daniel
Roux, EPSITEC SA and Denis Dumoulin, 1997): ten multi-instrument MIDI songs with drums, 96 to
140 BPM in 4/4, each several minutes long. An excerpt starts at a random point (not on a bar
line) and runs ``seconds``; its truth is the MIDI file's own beats and bar lines, moved to where
its notes are played: six of the ten files play every note about a tenth of a beat (some 20 of
192 ticks, 45-68 ms) after the file's grid.
"""

from __future__ import annotations

import random
from pathlib import Path

import numpy as np
import pretty_midi

from music_analyzer.corpus.truth import Truth

FOLDER = Path("/usr/share/planetblupi/music")


def songs() -> list[Path]:
    return sorted(FOLDER.glob("*.mid"))


def played_after_grid(midi: pretty_midi.PrettyMIDI) -> float:
    """Ticks by which the notes start after the file's beat grid: where note starts are most
    common within a sixteenth (the mean over that tick and its two neighbours, for notes played a
    tick early or late), between minus and plus half a sixteenth."""
    sixteenth = max(midi.resolution // 4, 1)
    ticks = np.array([midi.time_to_tick(n.start) for i in midi.instruments for n in i.notes], dtype=int)
    if ticks.size == 0:
        return 0.0
    counts = np.bincount(ticks % sixteenth, minlength=sixteenth).astype(float)
    near = np.arange(-1, 2)
    place = int(np.argmax(sum(np.roll(counts, -k) for k in near)))
    window = counts[(place + near) % sixteenth]
    late = place + float(window @ near / max(window.sum(), 1.0))
    return late - sixteenth if late > sixteenth / 2 else late


def _moved(midi: pretty_midi.PrettyMIDI, times: np.ndarray, ticks: float) -> np.ndarray:
    """``times`` (s) moved by ``ticks`` at the tempo in force at each."""
    changes, tempi = midi.get_tempo_changes()
    tempo = tempi[np.maximum(np.searchsorted(changes, times, side="right") - 1, 0)]
    return times + ticks * 60.0 / (tempo * midi.resolution)


def excerpt(path: Path, rng: random.Random, seconds: float = 45.0) -> tuple[pretty_midi.PrettyMIDI, Truth]:
    midi = pretty_midi.PrettyMIDI(str(path))
    length = midi.get_end_time()
    start = rng.uniform(5.0, max(5.0, length - seconds - 5.0))
    end = start + seconds
    out = pretty_midi.PrettyMIDI(initial_tempo=float(midi.get_tempo_changes()[1][0]))
    for instrument in midi.instruments:
        copy = pretty_midi.Instrument(program=instrument.program, is_drum=instrument.is_drum, name=instrument.name)
        for n in instrument.notes:
            if n.end > start and n.start < end:
                copy.notes.append(pretty_midi.Note(velocity=n.velocity, pitch=n.pitch, start=max(n.start, start) - start,
                                                   end=min(n.end, end) - start))
        for c in instrument.control_changes:
            if c.time < end:
                copy.control_changes.append(pretty_midi.ControlChange(c.number, c.value, max(c.time - start, 0.0)))
        if copy.notes:
            out.instruments.append(copy)
    numerator = midi.time_signature_changes[0].numerator if midi.time_signature_changes else 4
    late = played_after_grid(midi)
    truth = Truth(beats=_moved(midi, midi.get_beats(), late), downbeats=_moved(midi, midi.get_downbeats(), late), beats_per_bar=numerator,
                  sections=[(0.0, length, "A")])
    return out, truth.within(start, end)

"""Excerpts of the Planet Blupi game music (Debian ``planetblupi-music-midi``, GPL-3+, by Daniel
Roux, EPSITEC SA and Denis Dumoulin, 1997): ten multi-instrument MIDI songs with drums, 96 to
140 BPM in 4/4, each several minutes long. An excerpt starts at a random point (not on a bar
line) and runs ``seconds``; its truth is the MIDI file's own beats and bar lines.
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
    truth = Truth(beats=np.asarray(midi.get_beats()), downbeats=np.asarray(midi.get_downbeats()), beats_per_bar=numerator,
                  sections=[(0.0, length, "A")])
    return out, truth.within(start, end)

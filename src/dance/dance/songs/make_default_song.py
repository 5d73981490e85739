"""Synthesise the bundled default song and its ground truth (beats, bars, sections).

Run ``python -m dance.songs.make_default_song`` to rewrite ``default.ogg`` and ``default.json``.
A 4/4 song at 112 BPM whose sixteen-beat sections follow ``SECTIONS``: A verse (C major, straight
drums, soft pads), B chorus (F major, louder, bright lead, sixteenth hats), C bridge (A minor,
half-time drums, bells). Made by the project and licensed with it (Apache-2.0).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import soundfile as sf

SR = 22050
BPM = 112.0
SECTIONS = "ABACABB"
BEATS_PER_SECTION = 16
LEAD_IN = 0.5  # s of silence before the first downbeat
HERE = Path(__file__).resolve().parent

CHORDS = {  # root MIDI notes per bar (4 bars a section), triads
    "A": [(48, "maj"), (57, "min"), (53, "maj"), (55, "maj")],
    "B": [(53, "maj"), (55, "maj"), (48, "maj"), (53, "maj")],
    "C": [(57, "min"), (52, "min"), (50, "min"), (52, "maj")],
}
LEAD = [0, 2, 4, 7, 9, 7, 4, 2]


def hz(note: float) -> float:
    return 440.0 * 2.0 ** ((note - 69) / 12.0)


def envelope(n: int, attack: float, decay: float) -> np.ndarray:
    t = np.arange(n) / SR
    return np.minimum(1.0, t / max(attack, 1e-4)) * np.exp(-t / decay)


def kick(rng: np.random.Generator) -> np.ndarray:
    t = np.arange(int(0.3 * SR)) / SR
    phase = 2 * np.pi * np.cumsum(50 + 110 * np.exp(-t / 0.03)) / SR
    return np.sin(phase) * envelope(t.size, 0.001, 0.12)


def snare(rng: np.random.Generator) -> np.ndarray:
    n = int(0.2 * SR)
    noise = rng.standard_normal(n)
    noise = noise - np.convolve(noise, np.ones(4) / 4, mode="same")
    tone = np.sin(2 * np.pi * 185 * np.arange(n) / SR)
    return (0.6 * noise + 0.5 * tone) * envelope(n, 0.001, 0.06)


def hat(rng: np.random.Generator) -> np.ndarray:
    n = int(0.05 * SR)
    noise = rng.standard_normal(n)
    return (noise - np.roll(noise, 1)) * envelope(n, 0.0005, 0.012) * 0.5


def tone(note: float, seconds: float, kind: str, attack: float = 0.01, decay: float = 0.4) -> np.ndarray:
    n = int(seconds * SR)
    t = np.arange(n) / SR
    f = hz(note)
    if kind == "saw":
        wave = 2 * ((t * f) % 1.0) - 1
    elif kind == "square":
        wave = np.sign(np.sin(2 * np.pi * f * t)) * 0.6
    elif kind == "bell":
        wave = np.sin(2 * np.pi * f * t) + 0.4 * np.sin(2 * np.pi * 2.76 * f * t) * np.exp(-t / 0.2)
    else:
        wave = np.sin(2 * np.pi * f * t)
    return wave * envelope(n, attack, decay)


def add(track: np.ndarray, sound: np.ndarray, at: float, gain: float) -> None:
    start = int(round(at * SR))
    end = min(track.size, start + sound.size)
    if start < track.size:
        track[start:end] += gain * sound[: end - start]


def triad(root: int, quality: str) -> list[int]:
    return [root, root + (4 if quality == "maj" else 3), root + 7]


def render() -> tuple[np.ndarray, dict]:
    rng = np.random.default_rng(20261212)
    beat = 60.0 / BPM
    n_beats = len(SECTIONS) * BEATS_PER_SECTION
    duration = LEAD_IN + n_beats * beat + 2.0
    track = np.zeros(int(duration * SR))
    sounds = {"kick": kick(rng), "snare": snare(rng), "hat": hat(rng)}
    beats, downbeats, sections = [], [], []
    for s, label in enumerate(SECTIONS):
        start_beat = s * BEATS_PER_SECTION
        sections.append({"label": label, "start": LEAD_IN + start_beat * beat,
                         "end": LEAD_IN + (start_beat + BEATS_PER_SECTION) * beat})
        loud = 1.0 if label == "B" else 0.7
        for b in range(BEATS_PER_SECTION):
            t = LEAD_IN + (start_beat + b) * beat
            beats.append(t)
            bar, in_bar = divmod(b, 4)
            if in_bar == 0:
                downbeats.append(t)
            root, quality = CHORDS[label][bar]
            if label == "C":  # half time: kick on 1, snare on 3
                if in_bar == 0:
                    add(track, sounds["kick"], t, 0.9)
                if in_bar == 2:
                    add(track, sounds["snare"], t, 0.6)
            else:
                if in_bar in (0, 2) or (label == "B" and in_bar == 3):
                    add(track, sounds["kick"], t if in_bar != 3 else t + beat / 2, 0.9 * loud)
                if in_bar in (1, 3):
                    add(track, sounds["snare"], t, 0.7 * loud)
            subdivisions = 4 if label == "B" else 2
            for k in range(subdivisions):
                add(track, sounds["hat"], t + k * beat / subdivisions, 0.25 * loud * (1.3 if k == 0 else 1.0))
            bass_note = root - 12 + (7 if in_bar == 2 and label != "C" else 0)
            add(track, tone(bass_note, beat * 0.9, "saw" if label == "B" else "sine", 0.005, 0.25), t, 0.35)
            if in_bar == 0:
                chord_kind = "bell" if label == "C" else "sine"
                for note in triad(root, quality):
                    add(track, tone(note + 12, 4 * beat, chord_kind, 0.05 if label != "C" else 0.002, 1.2), t, 0.12)
            if label == "B":
                note = root + 24 + LEAD[(b * 2) % len(LEAD)]
                add(track, tone(note, beat * 0.45, "square", 0.005, 0.15), t, 0.12)
                add(track, tone(root + 24 + LEAD[(b * 2 + 1) % len(LEAD)], beat * 0.45, "square", 0.005, 0.15), t + beat / 2, 0.1)
    track = 0.9 * track / np.max(np.abs(track))
    truth = {"audio": "default.ogg", "tempo_bpm": BPM, "beats_per_bar": 4, "beats": beats,
             "downbeats": downbeats, "labels": SECTIONS, "sections": sections,
             "license": "Apache-2.0, made by the dance project"}
    return track.astype(np.float32), truth


def main() -> int:
    audio, truth = render()
    sf.write(HERE / "default.ogg", audio, SR, format="OGG", subtype="VORBIS")
    (HERE / "default.json").write_text(json.dumps(truth, indent=1) + "\n")
    print(HERE / "default.ogg", f"{audio.size / SR:.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Sound without a beat, the corpus's negative examples: speech (espeak-ng, Debian, in one of its
voices and languages), applause (many hand claps at random times) and noise with mains hum. The
truth has no beats; the tracker must say there is none, and the network learns from the
development part what is not a beat.
"""

from __future__ import annotations

import random
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import soundfile as sf
import soxr

KINDS = ("speech", "speech", "speech", "applause", "noise")
VOICES = ("en", "en-us", "en-gb-scotland", "de", "fr", "es", "it", "nl", "pt", "sv", "pl", "cs", "fi", "el", "hi", "ja")
WORDS = ("the", "robot", "music", "tonight", "weather", "station", "morning", "people", "garden", "window", "table",
         "river", "city", "number", "question", "answer", "little", "yellow", "quickly", "slowly", "between", "under",
         "because", "maybe", "always", "never", "listen", "remember", "yesterday", "tomorrow", "kitchen", "summer",
         "winter", "paper", "letter", "friend", "teacher", "doctor", "market", "ticket", "picture", "problem", "idea",
         "minute", "hour", "again", "almost", "around", "before", "after", "during", "without", "nothing", "something")


def _speech(rng: random.Random, seconds: float, sr: int) -> np.ndarray:
    espeak = shutil.which("espeak-ng")
    if espeak is None:
        raise FileNotFoundError("espeak-ng is not installed (Debian package espeak-ng)")
    sentences: list[str] = []
    while len(" ".join(sentences)) < seconds * 16:  # about 16 characters a second of speech
        words = [rng.choice(WORDS) for _ in range(rng.randint(4, 14))]
        sentences.append(" ".join(words).capitalize() + rng.choice((".", ".", "?", ",")))
    with tempfile.TemporaryDirectory() as scratch:
        wav = Path(scratch) / "speech.wav"
        subprocess.run([espeak, "-v", rng.choice(VOICES), "-s", str(rng.randint(120, 220)), "-p", str(rng.randint(25, 75)),
                        "-g", str(rng.randint(0, 12)), "-w", str(wav), " ".join(sentences)], check=True, capture_output=True)
        audio, rate = sf.read(str(wav), dtype="float32", always_2d=True)
    return soxr.resample(audio.mean(axis=1), rate, sr).astype(np.float32)[: int(seconds * sr)]


def _applause(rng: random.Random, seconds: float, sr: int) -> np.ndarray:
    """Claps (decaying noise bursts, 5-25 ms, random brightness) at Poisson times, 20-150 a second."""
    noise = np.random.default_rng(rng.randrange(1 << 30))
    y = np.zeros(int(seconds * sr), dtype=np.float64)
    rate = rng.uniform(20.0, 150.0)
    t = 0.0
    while t < seconds:
        t += noise.exponential(1.0 / rate)
        length = int(sr * noise.uniform(0.005, 0.025))
        start = int(t * sr)
        if start + length >= y.size:
            break
        burst = noise.standard_normal(length) * np.exp(-np.arange(length) / (length / 4))
        if noise.random() < 0.5:
            burst = np.diff(burst, prepend=0.0)  # brighter
        y[start: start + length] += noise.uniform(0.2, 1.0) * burst
    return y.astype(np.float32)


def _noise(rng: random.Random, seconds: float, sr: int) -> np.ndarray:
    n = int(seconds * sr)
    noise = np.random.default_rng(rng.randrange(1 << 30))
    spectrum = np.fft.rfft(noise.standard_normal(n)) / np.sqrt(np.maximum(np.arange(n // 2 + 1), 1.0) ** rng.uniform(0.0, 2.0))
    y = np.fft.irfft(spectrum, n)
    t = np.arange(n) / sr
    hum = sum(np.sin(2 * np.pi * rng.choice((50.0, 60.0)) * k * t) / k for k in (1, 2, 3))
    return (y / (np.std(y) + 1e-12) + rng.uniform(0.0, 2.0) * hum).astype(np.float32)


def sound(kind: str, rng: random.Random, seconds: float, sr: int) -> np.ndarray:
    """``seconds`` of ``kind`` (speech, applause or noise) at ``sr``, peak 0.7."""
    y = {"speech": _speech, "applause": _applause, "noise": _noise}[kind](rng, seconds, sr)
    peak = float(np.max(np.abs(y))) if y.size else 0.0
    return y * (0.7 / peak) if peak > 0 else y

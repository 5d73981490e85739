"""MIDI to audio with more than one synthesiser, and the degradations a song meets on the way to
a robot: a room's reverb, noise, a lossy codec, a small speaker, a quiet recording.

Synthesisers (Debian packages): fluidsynth with the FluidR3 GM, TimGM6mb and MuseScore General
soundfonts, and TiMidity++ with the freepats patches, a different engine altogether.
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pretty_midi
import scipy.signal
import soundfile as sf

SR = 22050
SOUNDFONTS = {
    "fluidr3": ("/usr/share/sounds/sf2/FluidR3_GM.sf2",),
    "timgm6mb": ("/usr/share/sounds/sf2/TimGM6mb.sf2",),
    "musescore": ("/usr/share/sounds/sf3/MuseScore_General_Full.sf3", "/usr/share/sounds/sf3/MuseScore_General.sf3"),
}
SYNTHS = (*SOUNDFONTS, "freepats")
FAST_SYNTHS = ("fluidr3", "timgm6mb", "freepats")  # MuseScore's compressed samples take 8 s to load
EFFECTS = ("clean", "reverb", "noise", "mp3", "speaker", "quiet")


def available_synths() -> tuple[str, ...]:
    found = [name for name, paths in SOUNDFONTS.items() if shutil.which("fluidsynth") and any(Path(p).is_file() for p in paths)]
    if shutil.which("timidity") and Path("/usr/share/midi/freepats").is_dir():
        found.append("freepats")
    return tuple(found)


def synthesize(midi: pretty_midi.PrettyMIDI | Path, wav: Path, synth: str, sr: int = SR) -> np.ndarray:
    """Render ``midi`` with ``synth``; returns mono float32 at ``sr`` (also written to ``wav``)."""
    with tempfile.TemporaryDirectory() as scratch:
        mid = Path(scratch) / "song.mid"
        if isinstance(midi, Path):
            shutil.copy(midi, mid)
        else:
            midi.write(str(mid))
        raw = Path(scratch) / "raw.wav"
        if synth == "freepats":
            command = ["timidity", "-Ow", "--preserve-silence", "-o", str(raw), "-s", str(sr), "--quiet=2", str(mid)]
        else:
            soundfont = next((p for p in SOUNDFONTS[synth] if Path(p).is_file()), None)
            if soundfont is None:
                raise FileNotFoundError(f"soundfont for {synth} not installed: {SOUNDFONTS[synth]}")
            command = ["fluidsynth", "-ni", "-q", "-g", "0.5", "-r", str(sr), "-F", str(raw), soundfont, str(mid)]
        result = subprocess.run(command, capture_output=True, check=False, timeout=600)
        if result.returncode != 0 or not raw.is_file():
            raise RuntimeError(f"{synth} failed: {result.stderr.decode(errors='replace')[-300:]}")
        audio, rate = sf.read(str(raw), dtype="float32", always_2d=True)
    mono = audio.mean(axis=1)
    if rate != sr:
        raise RuntimeError(f"{synth} rendered at {rate} Hz, asked for {sr}")
    peak = float(np.max(np.abs(mono))) if mono.size else 0.0
    mono = mono * (0.7 / peak) if peak > 0 else mono
    sf.write(str(wav), mono, sr, subtype="PCM_16")
    return mono


def _pink_noise(n: int, rng: np.random.Generator) -> np.ndarray:
    spectrum = np.fft.rfft(rng.standard_normal(n))
    spectrum /= np.sqrt(np.maximum(np.arange(spectrum.size), 1.0))
    noise = np.fft.irfft(spectrum, n)
    return noise / (np.std(noise) + 1e-12)


def with_extension(stem: Path, extension: str) -> Path:
    """``stem`` with ``extension`` appended: a song's name may hold a dot (MMA's groove
    ``yamaha/quando-g.s280``), which ``Path.with_suffix`` would take for an extension."""
    return stem.with_name(stem.name + extension)


def degrade(audio: np.ndarray, effect: str, out: Path, rng: np.random.Generator, sr: int = SR) -> Path:
    """Write ``audio`` with ``effect`` applied to ``out`` plus ``.wav`` (``.mp3`` for the codec); returns the path."""
    y = audio.astype(np.float64)
    if effect == "reverb":  # a room: exponentially decaying noise, RT60 0.4-1.2 s, mixed 30-60 %
        rt60 = rng.uniform(0.4, 1.2)
        t = np.arange(int(rt60 * sr)) / sr
        ir = rng.standard_normal(t.size) * np.exp(-6.9 * t / rt60)
        wet = scipy.signal.fftconvolve(y, ir)[: y.size]
        wet *= np.std(y) / (np.std(wet) + 1e-12)
        mix = rng.uniform(0.3, 0.6)
        y = (1 - mix) * y + mix * wet
    elif effect == "noise":  # pink noise at 6-20 dB SNR
        snr = rng.uniform(6.0, 20.0)
        y = y + _pink_noise(y.size, rng) * np.std(y) * 10 ** (-snr / 20)
    elif effect == "speaker":  # a phone speaker: 300-4000 Hz and soft clipping
        sos = scipy.signal.butter(4, (300.0, 4000.0), btype="bandpass", fs=sr, output="sos")
        y = scipy.signal.sosfilt(sos, y)
        y = np.tanh(3.0 * y / (np.max(np.abs(y)) + 1e-12)) / np.tanh(3.0)
    elif effect == "quiet":
        y = y * 10 ** (-rng.uniform(20.0, 30.0) / 20)
    peak = np.max(np.abs(y)) if y.size else 0.0
    if effect != "quiet" and peak > 0:
        y = y * (0.8 / peak)
    if effect == "mp3":
        wav = with_extension(out, ".tmp.wav")
        sf.write(str(wav), y.astype(np.float32), sr, subtype="PCM_16")
        mp3 = with_extension(out, ".mp3")
        bitrate = int(rng.choice([48, 64, 96, 128]))
        result = subprocess.run(["ffmpeg", "-v", "error", "-nostdin", "-y", "-i", str(wav), "-codec:a", "libmp3lame",
                                 "-b:a", f"{bitrate}k", str(mp3)], capture_output=True, check=False)
        wav.unlink()
        if result.returncode != 0:
            raise RuntimeError(f"ffmpeg mp3 encoding failed: {result.stderr.decode(errors='replace')[-300:]}")
        return mp3
    path = with_extension(out, ".wav")
    sf.write(str(path), y.astype(np.float32), sr, subtype="PCM_16")
    return path

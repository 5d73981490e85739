"""Audio in: any file libsndfile or ffmpeg can decode, any rate, mono or stereo, to mono at ``sr``."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import soundfile as sf
import soxr

from music_analyzer.errors import AnalysisError

ANALYSIS_SR = 22050
MAX_DURATION = 2 * 3600.0  # s; longer files are refused before decoding
SILENCE_RMS = 1e-4
BLOCK_FRAMES = 1 << 18


def load_audio(path: str | Path, sr: int = ANALYSIS_SR) -> np.ndarray:
    """Decode ``path`` to mono float32 at ``sr``, resampled once, in bounded blocks.

    Raises AnalysisError naming the file for a missing, empty, undecodable, too long or
    silent file.
    """
    path = Path(path)
    if not path.exists():
        raise AnalysisError(f"{path}: no such file")
    if not path.is_file():
        raise AnalysisError(f"{path}: not a file")
    if path.stat().st_size == 0:
        raise AnalysisError(f"{path}: the file is empty")
    try:
        audio = _load_soundfile(path, sr)
    except (sf.LibsndfileError, RuntimeError, TypeError) as error:
        audio = _load_ffmpeg(path, sr, str(error))
    if audio.size < sr // 10:
        raise AnalysisError(f"{path}: decoded to {audio.size / sr:.3f} s of audio; is the file truncated?")
    if not np.all(np.isfinite(audio)):
        raise AnalysisError(f"{path}: decoded samples are not finite")
    if _rms(audio) < SILENCE_RMS:
        raise AnalysisError(f"{path}: the audio is silent (RMS below {SILENCE_RMS:g}); nothing to dance to")
    return audio


def _rms(audio: np.ndarray) -> float:
    """RMS with a float64 sum, a block at a time (no float64 copy of an hour of samples)."""
    total = sum(float(np.dot(block.astype(np.float64), block)) for block in np.array_split(audio, max(1, audio.size // BLOCK_FRAMES)))
    return float(np.sqrt(total / max(audio.size, 1)))


def _load_soundfile(path: Path, sr: int) -> np.ndarray:
    with sf.SoundFile(str(path)) as handle:
        if handle.frames > 0 and handle.frames / handle.samplerate > MAX_DURATION:
            raise AnalysisError(f"{path}: {handle.frames / handle.samplerate:.0f} s is longer than {MAX_DURATION:.0f} s")
        stream = soxr.ResampleStream(handle.samplerate, sr, 1, dtype="float32") if handle.samplerate != sr else None
        # written into one array sized from the header (a list of blocks joined at the end would
        # hold the song twice); grown only if the header under-counts
        out = np.empty(int(np.ceil(max(handle.frames, 0) * sr / handle.samplerate)) + 64, dtype=np.float32)
        filled = 0
        while True:
            block = handle.read(BLOCK_FRAMES, dtype="float32", always_2d=True)
            last = block.shape[0] < BLOCK_FRAMES
            mono = block.mean(axis=1)
            samples = stream.resample_chunk(mono, last=last) if stream is not None else mono
            if filled + samples.size > out.size:
                out = np.resize(out, max(2 * out.size, filled + samples.size))
            out[filled: filled + samples.size] = samples
            filled += samples.size
            if last:
                break
    return out[:filled].copy() if filled < 0.9 * out.size else out[:filled]


def _load_ffmpeg(path: Path, sr: int, why: str) -> np.ndarray:
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        raise AnalysisError(f"{path}: not an audio file libsndfile can decode ({why}) and ffmpeg is not installed")
    command = [ffmpeg, "-v", "error", "-nostdin", "-i", str(path), "-t", str(MAX_DURATION),
               "-f", "f32le", "-ac", "1", "-ar", str(sr), "-"]
    result = subprocess.run(command, capture_output=True, check=False)
    if result.returncode != 0 or not result.stdout:
        detail = result.stderr.decode(errors="replace").strip().splitlines()
        raise AnalysisError(f"{path}: not a decodable audio file ({detail[-1] if detail else why})")
    return np.frombuffer(result.stdout, dtype=np.float32).copy()

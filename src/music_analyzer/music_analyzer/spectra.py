"""Spectrogram-derived frame quantities computed chunk by chunk, so that memory stays bounded.

A one-hour song at 22 050 Hz is 80 M samples; its 2048-point power spectrogram alone would be
0.6 GB (and its complex STFT twice that). ``framewise`` computes the same frames as
``librosa.stft(y, n_fft, hop_length, center=True)`` (zero padding at the ends; dsp.py) a chunk of
CHUNK_FRAMES at a time and keeps only what ``reduce`` makes of each chunk's power spectrogram:
a few rows per frame (mel bands, chroma, sums). Memory then grows with the frames kept, not
with the spectrogram: about 0.1 GB an hour on top of the decoded signal.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from music_analyzer import dsp

CHUNK_FRAMES = 4096  # 95 s at hop 512 and 22 050 Hz: a typical song is one chunk


def n_frames(samples: int, hop_length: int) -> int:
    """Frames of a centred STFT (librosa's ``center=True``)."""
    return 1 + samples // hop_length


def _framed(y: np.ndarray, frame_length: int, hop_length: int, chunk_frames: int):  # noqa: ANN202 - a generator
    """(first frame, the samples of frames [first, first + chunk)) of a centred, zero-padded framing."""
    total, half = n_frames(y.size, hop_length), frame_length // 2
    for first in range(0, total, chunk_frames):
        last = min(total, first + chunk_frames)
        yield first, _segment(y, first * hop_length - half, (last - 1) * hop_length - half + frame_length)


def chunks(y: np.ndarray, n_fft: int, hop_length: int, chunk_frames: int = CHUNK_FRAMES):  # noqa: ANN201 - a generator
    """(first frame, power spectrogram of frames [first, first + chunk)) for the whole signal."""
    for first, segment in _framed(y, n_fft, hop_length, chunk_frames):
        yield first, dsp.power_spectrogram(segment, n_fft, hop_length)


def framewise(y: np.ndarray, n_fft: int, hop_length: int, reduce: Callable[[np.ndarray], np.ndarray],
              chunk_frames: int = CHUNK_FRAMES) -> np.ndarray:
    """``reduce`` (power (bins, frames) -> (rows, frames)) over every chunk, joined along time."""
    parts = [reduce(power) for _, power in chunks(y, n_fft, hop_length, chunk_frames)]
    return np.concatenate(parts, axis=1) if parts else np.zeros((0, 0), dtype=np.float32)


def _segment(y: np.ndarray, start: int, stop: int) -> np.ndarray:
    """y[start:stop] with zeros outside the signal."""
    segment = np.zeros(stop - start, dtype=np.float32)
    lo, hi = max(start, 0), min(stop, y.size)
    if hi > lo:
        segment[lo - start: hi - start] = y[lo:hi]
    return segment


def _per_frame(y: np.ndarray, frame_length: int, hop_length: int, chunk_frames: int,
               compute: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
    """``compute`` (uncentred samples -> one value a frame) over the chunks of a centred framing."""
    parts = [compute(segment) for _, segment in _framed(y, frame_length, hop_length, chunk_frames)]
    return np.concatenate(parts) if parts else np.zeros(0, dtype=np.float32)


def frame_rms(y: np.ndarray, frame_length: int, hop_length: int, chunk_frames: int = CHUNK_FRAMES) -> np.ndarray:
    """``librosa.feature.rms(y=y, frame_length, hop_length)[0]`` (centred, zero padded), a chunk at a time."""
    return _per_frame(y, frame_length, hop_length, chunk_frames, lambda segment: dsp.frame_rms(segment, frame_length, hop_length))


def frame_zero_crossings(y: np.ndarray, frame_length: int, hop_length: int, chunk_frames: int = CHUNK_FRAMES) -> np.ndarray:
    """``librosa.feature.zero_crossing_rate(y, frame_length, hop_length)[0]``, a chunk at a time
    (its first and last frames padded with zeros, where librosa repeats the edge sample)."""
    return _per_frame(y, frame_length, hop_length, chunk_frames,
                      lambda segment: dsp.zero_crossing_rate(segment, frame_length, hop_length))


def local(envelope: np.ndarray, window: int, compute: Callable[[np.ndarray], np.ndarray],
          chunk_frames: int = 8 * CHUNK_FRAMES) -> np.ndarray:
    """``compute`` (an envelope -> one value a frame, each from the ``window`` frames around it,
    e.g. a tempogram) over chunks of the envelope with ``window`` frames of margin each side."""
    if envelope.size <= chunk_frames:
        return compute(envelope)
    parts = []
    for first in range(0, envelope.size, chunk_frames):
        last = min(envelope.size, first + chunk_frames)
        lo, hi = max(0, first - window), min(envelope.size, last + window)
        parts.append(compute(envelope[lo:hi])[first - lo: first - lo + last - first])
    return np.concatenate(parts)

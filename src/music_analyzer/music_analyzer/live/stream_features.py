"""The beat network's features computed on a stream, a block of samples at a time.

The same frames as ``beat_features`` on the whole signal (centred frames every HOP samples, the
signal zero before its start), each computed as soon as the samples its widest window needs
have arrived: frame f at sample f * HOP is ready HARMONY_FFT / 2 samples later (93 ms). The one
difference: the level the signal is scaled to is its RMS so far, not over the whole song, which
a stream does not have.
"""

from __future__ import annotations

import numpy as np

from music_analyzer.beat_features import (
    HARMONY_FFT,
    HOP,
    N_FEATURES,
    N_FFT,
    N_MELS,
    RISE_LAG,
    SR,
    TARGET_RMS,
    assemble,
    harmony_rows,
    mel_rows,
)
from music_analyzer.dsp import power_spectrogram

LOOKAHEAD = HARMONY_FFT // 2  # samples after a frame's centre its features need


class StreamingBeatFeatures:
    """``push`` blocks of mono samples at SR; get back the feature frames they complete."""

    def __init__(self, sr: int = SR, gain: float | None = None) -> None:
        if sr != SR:
            raise ValueError(f"beat features need {SR} Hz audio, got {sr} Hz")
        self.fixed_gain = gain
        self.next_frame = 0
        self.samples_seen = 0
        self._buffer = np.zeros(0, dtype=np.float32)
        self._buffer_start = 0  # the stream index of _buffer[0]
        self._sum_squares = 0.0
        self._before: np.ndarray | None = None  # log-mel of the RISE_LAG frames before next_frame

    @property
    def gain(self) -> float:
        if self.fixed_gain is not None:
            return self.fixed_gain
        rms = float(np.sqrt(self._sum_squares / self.samples_seen)) if self.samples_seen else 0.0
        return TARGET_RMS / rms if rms > 1e-8 else 1.0

    def push(self, block: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
        """The features (N_FEATURES, n) and levels (n,) of the frames ``block`` completes, and the
        index of the first of them (n may be 0)."""
        block = np.asarray(block, dtype=np.float32).reshape(-1)
        self._sum_squares += float(np.square(block, dtype=np.float64).sum())
        self.samples_seen += block.size
        self._buffer = np.concatenate([self._buffer, block])
        first = self.next_frame
        last = (self.samples_seen - LOOKAHEAD) // HOP  # the last frame whose widest window is complete
        if last < first:
            return np.zeros((N_FEATURES, 0), dtype=np.float32), np.zeros(0, dtype=np.float32), first
        gain = self.gain
        rows = mel_rows(power_spectrogram(self._window(first, last, N_FFT), N_FFT, HOP), gain)
        harmony = harmony_rows(power_spectrogram(self._window(first, last, HARMONY_FFT), HARMONY_FFT, HOP), gain)
        mel = rows[:N_MELS]
        before = self._before if self._before is not None else np.repeat(mel[:, :1], RISE_LAG, axis=1)
        values, level_db = assemble(mel, rows[N_MELS], harmony, before)
        self._before = np.concatenate([before, mel], axis=1)[:, -RISE_LAG:]
        self.next_frame = last + 1
        keep_from = self.next_frame * HOP - LOOKAHEAD  # what the next frame's widest window starts at
        if keep_from > self._buffer_start:
            self._buffer = self._buffer[keep_from - self._buffer_start:]
            self._buffer_start = keep_from
        return values, level_db, first

    def _window(self, first: int, last: int, n_fft: int) -> np.ndarray:
        """The samples frames first..last of an ``n_fft`` window cover, zeros before the stream."""
        start = first * HOP - n_fft // 2
        stop = last * HOP - n_fft // 2 + n_fft
        out = np.zeros(stop - start, dtype=np.float32)
        lo = max(start, self._buffer_start)
        if stop > lo:
            out[lo - start:] = self._buffer[lo - self._buffer_start: stop - self._buffer_start]
        return out

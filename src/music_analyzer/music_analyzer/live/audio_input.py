"""Audio in, a block at a time, each block stamped with the moment its first sample was captured.

Two inputs share one interface: a sound device (PortAudio through ``sounddevice``; chosen by
name or index) and a file played at real-time speed (or as fast as it decodes, for
evaluations). Blocks are mono float32 at the tracker's rate (SR); a device that will not
capture at SR captures at its own default rate, resampled on the fly. Stamps are on the
``clock`` the caller gives (the ROS clock in the node, the backend's in ``dance live``): for a
device, the clock's time when the block arrived less the time since the ADC captured its first
sample (PortAudio's input timestamps, so the device's latency is included); for a file, the
clock's time when it started playing plus the sample's time in the file.

Failures end the input with ``error`` set and ``on_end`` called, never with an exception in
the caller's thread: a device that disappears mid-song stops the blocks and says so.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from music_analyzer.beat_features import SR
from music_analyzer.errors import AnalysisError

BLOCK = 1024  # samples: 46 ms at 22 050 Hz
Block = Callable[[np.ndarray, float], None]  # (samples, capture time of the first, on the clock)


class AudioInputError(AnalysisError):
    """The input cannot be opened or read: no such device or file, a refused sample rate."""


class AudioInput:
    """Blocks of mono samples at SR to ``on_block``; ``on_end`` once when they stop."""

    def __init__(self, clock: Callable[[], float] = time.monotonic, block: int = BLOCK) -> None:
        self.clock = clock
        self.block = block
        self.error = ""
        self.finished = threading.Event()
        self.samples = 0  # delivered so far

    @property
    def name(self) -> str:
        raise NotImplementedError

    def start(self, on_block: Block, on_end: Callable[[], None] | None = None) -> None:
        raise NotImplementedError

    def stop(self) -> None:
        raise NotImplementedError

    def _end(self, on_end: Callable[[], None] | None, error: str = "") -> None:
        if self.finished.is_set():
            return
        self.error = self.error or error
        self.finished.set()
        if on_end is not None:
            on_end()


class FileInput(AudioInput):
    """A decoded file played at real-time speed (``realtime``) or as fast as it is read."""

    def __init__(self, path: str | Path, clock: Callable[[], float] = time.monotonic, block: int = BLOCK,
                 realtime: bool = True, sleep: Callable[[float], None] = time.sleep) -> None:
        super().__init__(clock, block)
        from music_analyzer.audio import load_audio

        self.path = Path(path)
        try:
            self.audio = load_audio(self.path, SR)
        except AnalysisError as error:
            raise AudioInputError(str(error)) from None
        self.realtime = realtime
        self.sleep = sleep
        self.start_time = 0.0  # on the clock: when the file's first sample played
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    @property
    def name(self) -> str:
        return str(self.path)

    @property
    def duration(self) -> float:
        return self.audio.size / SR

    def start(self, on_block: Block, on_end: Callable[[], None] | None = None) -> None:
        self.start_time = self.clock()
        self._thread = threading.Thread(target=self._run, args=(on_block, on_end), name="file-input", daemon=True)
        self._thread.start()

    def run(self, on_block: Block) -> None:
        """Every block in this thread (as fast as they are read unless ``realtime``)."""
        self.start_time = self.clock()
        self._run(on_block, None)

    def _run(self, on_block: Block, on_end: Callable[[], None] | None) -> None:
        try:
            for first in range(0, self.audio.size, self.block):
                if self._stop.is_set():
                    break
                stamp = self.start_time + first / SR
                if self.realtime:  # a block is heard once its last sample has played
                    wait = stamp + self.block / SR - self.clock()
                    if wait > 0:
                        self.sleep(wait)
                on_block(self.audio[first: first + self.block], stamp)
                self.samples = min(self.audio.size, first + self.block)
        except Exception as error:  # noqa: BLE001 - the consumer's failure ends the input, reported
            self._end(on_end, f"{self.name}: stopped: {error}")
            return
        self._end(on_end)

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None and self._thread is not threading.current_thread():
            self._thread.join(timeout=2.0)


class DeviceInput(AudioInput):
    """A PortAudio capture device, by name (a unique part of it) or index."""

    def __init__(self, device: str | int | None = None, clock: Callable[[], float] = time.monotonic, block: int = BLOCK,
                 samplerate: float | None = None) -> None:
        super().__init__(clock, block)
        try:
            import sounddevice
        except OSError as error:  # the PortAudio library is missing
            raise AudioInputError(f"audio input: {error} (Debian package libportaudio2)") from None
        self._sd = sounddevice
        self.device = device
        try:
            info = sounddevice.query_devices(device, kind="input")
        except (ValueError, sounddevice.PortAudioError) as error:  # no such name; no such index
            names = [d["name"] for d in sounddevice.query_devices() if d["max_input_channels"] > 0]
            raise AudioInputError(f"--input {device}: {error}; the input devices are: {', '.join(names) or 'none'}") from None
        self.info = info
        self.requested_rate = samplerate
        self._stream: Any = None
        self._resampler = None

    @property
    def name(self) -> str:
        return str(self.info["name"])

    def _open(self, rate: float, callback: Callable[..., None], finished: Callable[[], None]) -> object:
        return self._sd.InputStream(device=self.info["index"], samplerate=rate, channels=1, dtype="float32",
                                    blocksize=self.block, callback=callback, finished_callback=finished)

    def start(self, on_block: Block, on_end: Callable[[], None] | None = None) -> None:
        rates = [self.requested_rate] if self.requested_rate else [float(SR), float(self.info["default_samplerate"])]
        rate = rates[0]

        def callback(indata: np.ndarray, frames: int, times: object, status: object) -> None:
            now = self.clock()
            captured = getattr(times, "inputBufferAdcTime", 0.0)
            current = getattr(times, "currentTime", 0.0)
            delay = current - captured if captured > 0 and current >= captured else frames / rate
            samples = indata[:, 0].copy()
            if self._resampler is not None:
                samples = self._resampler.resample_chunk(samples)
            self.samples += samples.size
            on_block(samples.astype(np.float32), now - delay)

        def finished() -> None:
            self._end(on_end, "" if self._stopping else f"--input {self.name}: the device stopped delivering audio")

        self._stopping = False
        last_error = ""
        for rate in rates:
            try:
                stream = self._open(rate, callback, finished)
            except self._sd.PortAudioError as error:
                last_error = str(error)
                continue
            if rate != SR:
                import soxr

                self._resampler = soxr.ResampleStream(rate, SR, 1, dtype="float32")
            self._stream = stream
            self._stream.start()
            return
        raise AudioInputError(f"--input {self.name}: cannot capture at {' or '.join(f'{r:.0f}' for r in rates)} Hz: "
                              f"{last_error}")

    def stop(self) -> None:
        self._stopping = True
        if self._stream is not None:
            try:
                self._stream.stop()
                self._stream.close()
            except self._sd.PortAudioError:
                pass  # it was already gone
            self._stream = None


def open_input(spec: str, clock: Callable[[], float] = time.monotonic, realtime: bool = True,
               samplerate: float | None = None) -> AudioInput:
    """A file (a path that exists, or has an audio suffix) or a sound device (a name, an index, or
    ``default``)."""
    path = Path(spec)
    if path.exists() or path.suffix.lower() in {".wav", ".flac", ".ogg", ".mp3", ".m4a", ".aiff", ".opus"}:
        return FileInput(path, clock, realtime=realtime)
    return DeviceInput(device_spec(spec), clock, samplerate=samplerate)


def device_spec(spec: str) -> str | int | None:
    """A sound device as a user names it (a unique part of its name, an index, or ``default``) as
    sounddevice takes it."""
    return None if spec in ("", "default") else int(spec) if spec.isdigit() else spec

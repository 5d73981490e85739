"""Audio out: a decoded song played on a sound device (PortAudio through ``sounddevice``; chosen
by name or index) so that its first sample sounds at a given moment of the caller's clock (the
ROS clock in music_player, whose beats and the robot's dance are timed on it).

The first callback maps the clock to the device: the buffer it fills sounds when the clock
reads its time at the callback plus PortAudio's lead (the buffer's DAC time less the stream's
current time, so the device's latency is counted); until the song's first sample, every callback
maps it again (a device's first reports can be off by a tenth of a second, so start the
playback a second or more ahead). From there the song advances a buffer at a
time on the device's own clock, and is moved back onto the caller's clock (samples skipped or
silence inserted) only when the two drift more than ``RESYNC`` s apart: a correction at every
buffer would click. Failures end the playback with ``error`` set, never with an exception in the
caller's thread.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from music_analyzer.errors import AnalysisError

RESYNC = 0.02  # s of drift between the device's clock and the caller's before the song is moved back onto it


class PlaybackError(AnalysisError):
    """The output cannot be opened: no such device, a refused sample rate, no PortAudio."""


class DevicePlayback:
    """The output device ``device`` (None: the default; a unique part of a name, or an index)."""

    def __init__(self, device: str | int | None = None, clock: Callable[[], float] = time.time) -> None:
        try:
            import sounddevice
        except OSError as error:  # the PortAudio library is missing
            raise PlaybackError(f"audio_output: {error} (Debian package libportaudio2)") from None
        self._sd = sounddevice
        self.audio = np.zeros(0, dtype=np.float32)
        self.sr = 0
        self.clock = clock
        try:
            self.info = sounddevice.query_devices(device, kind="output")
        except (ValueError, sounddevice.PortAudioError) as error:  # no such name; no such index
            names = [d["name"] for d in sounddevice.query_devices() if d["max_output_channels"] > 0]
            raise PlaybackError(f"audio_output {device}: {error}; the output devices are: {', '.join(names) or 'none'}") from None
        self.error = ""
        self.finished = threading.Event()
        self.position: int | None = None  # the song's sample the next buffer starts with
        self.resyncs = 0
        self._stream: Any = None
        self._stopping = False

    @property
    def name(self) -> str:
        return str(self.info["name"])

    @property
    def samplerate(self) -> float:
        """The device's own rate: decode the song at it."""
        return float(self.info["default_samplerate"])

    def start(self, audio: np.ndarray, sr: int, at: float) -> None:
        """Play mono ``audio`` at ``sr``, its first sample sounding at ``at`` on the clock (silence
        until then). Raises PlaybackError when the device refuses the stream."""
        self.audio, self.sr = np.ascontiguousarray(audio, dtype=np.float32), int(sr)

        def callback(outdata: np.ndarray, frames: int, times: Any, status: Any) -> None:
            now = self.clock()
            dac, current = getattr(times, "outputBufferDacTime", 0.0), getattr(times, "currentTime", 0.0)
            lead = dac - current if dac > 0 and dac >= current else 0.0
            due = int(round((now + lead - at) * self.sr))  # the sample that should sound now
            if self.position is None or self.position + frames <= 0:
                self.position = due  # silence still: follow the clock, whatever the device's first reports were
            elif abs(due - self.position) > RESYNC * self.sr:
                self.resyncs += 1
                self.position = due
            first = self.position
            outdata.fill(0.0)
            lo, hi = max(first, 0), min(first + frames, self.audio.size)
            if hi > lo:
                outdata[lo - first: hi - first, 0] = self.audio[lo:hi]
            self.position = first + frames
            if first >= self.audio.size:
                raise self._sd.CallbackStop

        def finished() -> None:
            if not self._stopping and (self.position is None or self.position < self.audio.size):
                self.error = self.error or f"audio_output {self.name}: the device stopped playing"
            self.finished.set()

        try:
            self._stream = self._sd.OutputStream(device=self.info["index"], samplerate=self.sr, channels=1, dtype="float32",
                                                 callback=callback, finished_callback=finished)
            self._stream.start()
        except self._sd.PortAudioError as error:
            raise PlaybackError(f"audio_output {self.name}: cannot play at {self.sr} Hz: {error}") from None

    def stop(self) -> None:
        self._stopping = True
        if self._stream is not None:
            self._stream.stop()
            self._stream.close()
            self._stream = None
        self.finished.set()


def play_file(spec: str, path: str, at: float, clock: Callable[[], float] = time.time) -> DevicePlayback:
    """The song at ``path``, decoded at the device's own rate, playing on the device ``spec`` names
    (live.audio_input.device_spec) so that its first sample sounds at ``at`` on ``clock``. Raises
    PlaybackError (the device) or the decoder's AnalysisError (the file)."""
    from music_analyzer.audio import load_audio
    from music_analyzer.live.audio_input import device_spec

    playback = DevicePlayback(device_spec(spec), clock)
    rate = int(playback.samplerate)
    playback.start(load_audio(path, rate), rate, at)
    return playback

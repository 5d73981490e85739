"""The song played on a sound device: what a bad device name gets, and the clock mapping of the
stream's callback (a stand-in stream; the real PortAudio on a PulseAudio server is exercised
through music_player in test/test_music_player_node.py)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from music_analyzer.playback import DevicePlayback, PlaybackError


def test_no_such_device_is_one_line_naming_it_and_the_devices_there_are() -> None:
    with pytest.raises(PlaybackError) as raised:
        DevicePlayback("no such sound card")
    message = str(raised.value)
    assert message.startswith("audio_output no such sound card:") and "the output devices are:" in message
    assert "\n" not in message


def _playback_with_stand_in_stream(clock: list[float]) -> tuple[DevicePlayback, dict]:
    playback = DevicePlayback.__new__(DevicePlayback)
    import threading

    import sounddevice

    stream: dict = {}

    class Stream:
        def __init__(self, **kwargs: object) -> None:
            stream.update(kwargs)

        def start(self) -> None:
            pass

    playback._sd = SimpleNamespace(OutputStream=Stream, PortAudioError=sounddevice.PortAudioError, CallbackStop=sounddevice.CallbackStop)
    playback.clock = lambda: clock[0]
    playback.info = {"name": "speaker", "index": 0, "default_samplerate": 100.0}
    playback.error, playback.finished, playback.position, playback.resyncs, playback._stopping = "", threading.Event(), None, 0, False
    return playback, stream


def test_the_song_starts_where_the_clock_says_and_then_follows_the_devices_clock() -> None:
    """At 1000 Hz with buffers of 10 samples: the buffers before the start are silence mapped anew
    each time; the song's first sample lands at the start; a clock read jittering by 4 ms (under
    RESYNC) moves nothing (no clicks); a drift past RESYNC moves the song back onto the clock."""
    import sounddevice

    clock = [1000.0]
    playback, stream = _playback_with_stand_in_stream(clock)
    song = np.arange(1, 3001, dtype=np.float32)  # sample k holds k + 1: where each lands shows
    playback.start(song, 1000, at=1000.5)
    fill = stream["callback"]
    out = np.zeros((10, 1), dtype=np.float32)

    def buffer(now: float, lead: float = 0.05) -> np.ndarray:
        clock[0] = now
        fill(out, 10, SimpleNamespace(outputBufferDacTime=10.0 + lead, currentTime=10.0), None)
        return out[:, 0].copy()

    assert not buffer(1000.0).any() and not buffer(1000.1).any(), "silence before the start"
    first = buffer(1000.447)  # sounds at 1000.497: three samples of silence, then the song
    np.testing.assert_array_equal(first, [0, 0, 0, 1, 2, 3, 4, 5, 6, 7])
    np.testing.assert_array_equal(buffer(1000.457 + 0.004), np.arange(8, 18)), "jitter of 4 ms: the next samples in order"
    assert playback.resyncs == 0
    late = buffer(1000.90)  # the device's clock lost 0.43 s on the caller's
    assert playback.resyncs == 1 and late[0] == song[450]
    with pytest.raises(sounddevice.CallbackStop):
        buffer(1004.0)

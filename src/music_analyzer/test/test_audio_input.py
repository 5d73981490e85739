"""Sound devices through the real PortAudio (sounddevice): an ALSA capture device that reads a
raw file (ALSA's ``file`` plugin over ``null``) stands in for a microphone. PortAudio reads its
devices once, at import, so each case runs in a fresh process with its own ~/.asoundrc."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np

from music_analyzer.live.audio_input import DeviceInput

ASOUNDRC = """
pcm.dance_capture {{
    type file
    slave.pcm null
    file "/dev/null"
    infile "{infile}"
    format "raw"
    hint {{ show on description "dance test capture" }}
}}
"""

CAPTURE = textwrap.dedent("""
    import json, sys, threading, time
    import numpy as np
    from music_analyzer.live.audio_input import AudioInputError, DeviceInput
    rate = float(sys.argv[2]) if len(sys.argv) > 2 else None
    try:
        audio = DeviceInput(int(sys.argv[1]) if sys.argv[1].isdigit() else sys.argv[1], samplerate=rate)
    except AudioInputError as error:
        print(json.dumps({"error": str(error)})); sys.exit(0)
    blocks, stamps, done = [], [], threading.Event()
    def on_block(samples, stamp):
        blocks.append(samples); stamps.append(stamp)
        if sum(b.size for b in blocks) >= 22050: done.set()
    try:
        audio.start(on_block, done.set)
    except AudioInputError as error:
        print(json.dumps({"error": str(error)})); sys.exit(0)
    done.wait(20.0)
    audio.stop()
    y = np.concatenate(blocks) if blocks else np.zeros(0)
    print(json.dumps({"name": audio.name, "samples": int(y.size), "rms": float(np.sqrt(np.mean(y ** 2))) if y.size else 0.0,
                      "stamps_increase": bool(np.all(np.diff(stamps) > 0)), "error": audio.error}))
""")


def _run(tmp_path: Path, *argv: str) -> dict:
    # the file plugin hands its raw bytes over in the stream's own format: float32, as DeviceInput opens it
    tone = (0.3 * np.sin(2 * np.pi * 440 * np.arange(22050 * 3) / 22050)).astype("<f4")
    infile = tmp_path / "in.raw"
    infile.write_bytes(tone.tobytes())
    (tmp_path / ".asoundrc").write_text(ASOUNDRC.format(infile=infile))
    env = {**os.environ, "HOME": str(tmp_path)}
    result = subprocess.run([sys.executable, "-c", CAPTURE, *argv], env=env, capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.strip().splitlines()[-1])


def test_a_capture_device_is_found_by_name_and_delivers_stamped_blocks(tmp_path: Path) -> None:
    got = _run(tmp_path, "dance_capture")
    assert not got["error"] and "dance_capture" in got["name"]
    assert got["samples"] >= 22050 and got["stamps_increase"]
    assert got["rms"] > 0.1, "the device's samples (a 440 Hz tone at 0.3) arrive as floats"


def test_no_such_device_is_one_line_naming_it_and_the_devices_there_are(tmp_path: Path) -> None:
    got = _run(tmp_path, "no such sound card")
    assert got["error"].startswith("--input no such sound card:") and "dance_capture" in got["error"]
    assert "\n" not in got["error"]


def test_a_device_index_with_no_device_is_one_line_naming_it(tmp_path: Path) -> None:
    got = _run(tmp_path, "99")
    assert got["error"].startswith("--input 99:") and "dance_capture" in got["error"]
    assert "\n" not in got["error"]


def test_a_sample_rate_the_device_refuses_is_one_line(tmp_path: Path) -> None:
    got = _run(tmp_path, "dance_capture", "12345678")
    assert "cannot capture at 12345678 Hz" in got["error"] and "\n" not in got["error"]


def test_a_device_that_stops_delivering_ends_the_input_with_a_message() -> None:
    """The stream's end (a device unplugged: PortAudio calls the finished callback without a stop
    asked for) is the input's end, with an error that names the device. A stand-in stream: PortAudio
    cannot unplug a device on demand."""
    audio = DeviceInput.__new__(DeviceInput)
    calls: dict[str, object] = {}

    class Stream:
        def __init__(self, finished: object) -> None:
            calls["finished"] = finished

        def start(self) -> None:
            pass

        def stop(self) -> None:
            pass

        def close(self) -> None:
            pass

    import threading
    import time

    import sounddevice

    audio.clock, audio.block, audio.samples = time.monotonic, 1024, 0
    audio.error, audio.finished = "", threading.Event()
    audio._sd, audio.device, audio.requested_rate, audio._stream, audio._resampler = sounddevice, "usb mic", None, None, None
    audio.info = {"name": "usb mic", "index": 3, "default_samplerate": 22050.0}
    audio._open = lambda rate, callback, finished: Stream(finished)  # type: ignore[method-assign]
    ended: list[bool] = []
    audio.start(lambda samples, stamp: None, lambda: ended.append(True))
    calls["finished"]()  # type: ignore[operator]
    assert ended and audio.finished.is_set()
    assert audio.error == "--input usb mic: the device stopped delivering audio"

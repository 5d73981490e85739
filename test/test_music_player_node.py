"""music_player on real rclpy: it plays whichever of the latched plan and analysis comes first."""

from __future__ import annotations

import contextlib
import json
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from ros_graph import select
from test_graph import LATCHED, SONG, wait_for


def test_a_plan_that_arrives_before_the_analysis_still_plays(ros_graph: Any, ros_node: Any) -> None:
    from builtin_interfaces.msg import Time

    from dance_interfaces.msg import Beat, DancePlan, MusicAnalysis, MusicSegment

    beats: list[Beat] = []
    ros_node.create_subscription(Beat, "/music/beat", beats.append, 50)
    plan_pub = ros_node.create_publisher(DancePlan, "/dance/plan", LATCHED)
    analysis_pub = ros_node.create_publisher(MusicAnalysis, "/music/analysis", LATCHED)
    ros_graph.start(select(["music_player"]), {"music": SONG})
    assert wait_for(ros_node, lambda: plan_pub.get_subscription_count() > 0 and analysis_pub.get_subscription_count() > 0,
                    60.0), ros_graph.log("music_player")[-2000:]

    start = time.time() + 2.0
    plan = DancePlan(audio=SONG)
    plan.header.stamp = Time(sec=int(start), nanosec=int((start % 1) * 1e9))
    plan_pub.publish(plan)
    assert wait_for(ros_node, lambda: "before the analysis" in ros_graph.log("music_player"), 10.0), \
        ros_graph.log("music_player")[-2000:]
    grid = [0.5 * i for i in range(8)]
    analysis_pub.publish(MusicAnalysis(audio=SONG, beats=grid, downbeats=grid[::4], beats_per_bar=4, labels="A",
                                       segments=[MusicSegment(index=0, start=0.0, end=4.0, beats=grid, label="A")]))

    assert wait_for(ros_node, lambda: len(beats) >= 4, 15.0), ros_graph.log("music_player")[-2000:]
    assert [b.index for b in beats[:4]] == [0, 1, 2, 3] and beats[0].segment_index == 0 and beats[0].label == "A"
    first = beats[0].header.stamp.sec + beats[0].header.stamp.nanosec * 1e-9
    assert abs(first - start) < 0.25, "on the plan's clock (less the calibrated latency offset, tens of ms)"


CAPTURE = """
import json, sys, time
import numpy as np
from music_analyzer.beat_features import SR
from music_analyzer.live.audio_input import DeviceInput
heard, stamps = [], []
capture = DeviceInput("pulse", clock=time.time)
capture.start(lambda block, stamp: (heard.append(block), stamps.append(stamp)))
print("listening", flush=True)
time.sleep(float(sys.argv[1]))
capture.stop()
y = np.concatenate(heard)
times = np.concatenate([s + np.arange(b.size) / SR for b, s in zip(heard, stamps)])
loud = times[np.abs(y) > 0.2]
onsets = loud[np.concatenate([[True], np.diff(loud) > 0.2])] if loud.size else loud
print(json.dumps({"onsets": onsets.tolist(), "error": capture.error}))
"""


@contextlib.contextmanager
def sound_server(folder: Path) -> Iterator[dict[str, str]]:
    """A PulseAudio server with one null sink (a speaker nobody hears) whose monitor is the default
    source, so that what a client plays can be captured with its timing. Yields the clients' environment."""
    runtime = folder / "pulse-run"
    runtime.mkdir()
    env = {**os.environ, "XDG_RUNTIME_DIR": str(runtime), "HOME": str(folder), "PULSE_SERVER": f"unix:{runtime}/native"}
    server = subprocess.Popen(["pulseaudio", "--daemonize=no", "--exit-idle-time=-1", "-n", "--use-pid-file=false",
                               "--log-target=stderr", "-L", "module-null-sink sink_name=speaker rate=44100",
                               "-L", f"module-native-protocol-unix auth-anonymous=1 socket={runtime}/native"],
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 20.0
        while subprocess.run(["pactl", "set-default-source", "speaker.monitor"], env=env, capture_output=True).returncode:
            assert server.poll() is None and time.monotonic() < deadline, f"pulseaudio did not start: {server.stderr.read() if server.stderr else ''}"
            time.sleep(0.1)
        yield env
    finally:
        server.terminate()
        server.wait(10)


def test_the_song_sounds_on_the_sound_device_at_the_plans_start(ros_graph: Any, ros_node: Any, tmp_path: Path,
                                                                 monkeypatch: Any) -> None:
    """music_player with audio_output:=pulse plays the plan's song through PortAudio on a PulseAudio
    server: each of its four clicks is heard, captured from the server's monitor with its time,
    where the plan's start stamp (less the calibrated latency offset) puts it."""
    import numpy as np
    import soundfile
    from builtin_interfaces.msg import Time

    from dance.calibration import read_latency_offset
    from dance_interfaces.msg import DancePlan, MusicAnalysis, MusicSegment

    rate = 44100
    song = np.zeros(int(2.5 * rate), dtype=np.float32)
    click = 0.8 * np.sin(2 * np.pi * 1000 * np.arange(441) / rate)
    for k in range(4):
        song[int(0.5 * k * rate): int(0.5 * k * rate) + click.size] = click
    path = tmp_path / "clicks.wav"
    soundfile.write(path, song, rate)
    with sound_server(tmp_path) as env:
        for name in ("XDG_RUNTIME_DIR", "PULSE_SERVER"):
            monkeypatch.setenv(name, env[name])
        listener = subprocess.Popen([sys.executable, "-c", CAPTURE, "9"], env=env, stdout=subprocess.PIPE, text=True)
        assert listener.stdout is not None and listener.stdout.readline().strip() == "listening"
        plan_pub = ros_node.create_publisher(DancePlan, "/dance/plan", LATCHED)
        analysis_pub = ros_node.create_publisher(MusicAnalysis, "/music/analysis", LATCHED)
        ros_graph.start(select(["music_player"]), {"music": str(path), "audio_output": "pulse"})
        assert wait_for(ros_node, lambda: plan_pub.get_subscription_count() > 0 and analysis_pub.get_subscription_count() > 0,
                        60.0), ros_graph.log("music_player")[-2000:]
        grid = [0.5 * i for i in range(4)]
        analysis_pub.publish(MusicAnalysis(audio=str(path), beats=grid, downbeats=grid[:1], beats_per_bar=4, labels="A",
                                           segments=[MusicSegment(index=0, start=0.0, end=2.0, beats=grid, label="A")]))
        start = time.time() + 3.0
        plan = DancePlan(audio=str(path))
        plan.header.stamp = Time(sec=int(start), nanosec=int((start % 1) * 1e9))
        plan_pub.publish(plan)
        out, _ = listener.communicate(timeout=60)
    heard = json.loads(out.strip().splitlines()[-1])
    log = ros_graph.log("music_player")
    assert "sound on" in log and not heard["error"], log[-2000:]
    expected = start - read_latency_offset() + np.array(grid)
    onsets = np.array(heard["onsets"])
    assert onsets.size == 4, f"clicks heard at {onsets - start} s from the stamp: {log[-1500:]}"
    offsets = onsets - expected
    print(f"clicks heard {1000 * offsets.round(4)} ms from where the plan puts them")  # seen with pytest -s
    assert abs(float(np.median(offsets))) < 0.03, offsets


def test_a_sound_device_that_cannot_be_opened_is_logged_and_the_beats_keep_time(ros_graph: Any, ros_node: Any) -> None:
    from builtin_interfaces.msg import Time

    from dance_interfaces.msg import Beat, DancePlan, MusicAnalysis, MusicSegment

    beats: list[Beat] = []
    ros_node.create_subscription(Beat, "/music/beat", beats.append, 50)
    plan_pub = ros_node.create_publisher(DancePlan, "/dance/plan", LATCHED)
    analysis_pub = ros_node.create_publisher(MusicAnalysis, "/music/analysis", LATCHED)
    ros_graph.start(select(["music_player"]), {"music": SONG, "audio_output": "no such sound card"})
    assert wait_for(ros_node, lambda: plan_pub.get_subscription_count() > 0 and analysis_pub.get_subscription_count() > 0,
                    60.0), ros_graph.log("music_player")[-2000:]
    grid = [0.5 * i for i in range(8)]
    analysis_pub.publish(MusicAnalysis(audio=SONG, beats=grid, downbeats=grid[::4], beats_per_bar=4, labels="A",
                                       segments=[MusicSegment(index=0, start=0.0, end=4.0, beats=grid, label="A")]))
    start = time.time() + 1.5
    plan = DancePlan(audio=SONG)
    plan.header.stamp = Time(sec=int(start), nanosec=int((start % 1) * 1e9))
    plan_pub.publish(plan)
    assert wait_for(ros_node, lambda: len(beats) >= 4, 15.0), ros_graph.log("music_player")[-2000:]
    log = ros_graph.log("music_player")
    assert "audio_output no such sound card:" in log and "keeping time without sound" in log, log[-2000:]
    assert all(ros_graph.alive().values())

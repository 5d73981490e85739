"""Node music_listener: music as it is heard, from a sound device or a file played in real time.

Publishes /music/beat_prediction (each next beat before it sounds, stamped with the time it
will sound on this node's clock) and /music/live_bar (each bar just heard, summarised as the
offline segments are). Every block is stamped on the ROS clock at the moment its first sample
was captured, so the stamps are in the time base the driver uses. The tracking runs in a
worker thread, not in the audio callback.

An input that cannot be opened, or stops (a device unplugged, the file's end), is logged in one
line; a last prediction with ``has_beat`` false tells the planner to bring the robot to rest,
and a device is tried again every ``reopen_seconds``. The node stays up.
"""

from __future__ import annotations

import queue
import threading

import numpy as np
from rclpy.node import Node

from dance_interfaces.msg import BeatPrediction as BeatPredictionMsg
from dance_interfaces.msg import LiveBar as LiveBarMsg
from dance_nodes.parameters import MUSIC_LISTENER
from dance_nodes.schema import ParameterError, declare
from dance_nodes.spin import run
from music_analyzer.live.audio_input import AudioInput, AudioInputError, FileInput, open_input
from music_analyzer.live.tracker import BeatPrediction, LiveBar, OnlineBeatTracker, StreamClock, no_beat
from music_analyzer.messages import bar_msg, prediction_msg


class MusicListenerNode(Node):
    def __init__(self) -> None:
        super().__init__("music_listener")
        try:
            self.params = declare(self, MUSIC_LISTENER)
        except ParameterError as error:
            raise SystemExit(str(error)) from None
        self.prediction_pub = self.create_publisher(BeatPredictionMsg, "/music/beat_prediction", 10)
        self.bar_pub = self.create_publisher(LiveBarMsg, "/music/live_bar", 10)
        self.blocks: queue.Queue[tuple[np.ndarray, float] | None] = queue.Queue()
        self.audio: AudioInput | None = None
        self.tracker = OnlineBeatTracker()
        self.last: BeatPrediction | None = None
        self.worker = threading.Thread(target=self._work, name="listener-worker", daemon=True)
        self.worker.start()
        self.timer = self.create_timer(float(self.params["reopen_seconds"]), self._ensure_input)
        self._ensure_input()

    def now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _ensure_input(self) -> None:
        """Open the input if it is not running (at start, and after a device failed)."""
        if self.audio is not None and not self.audio.finished.is_set():
            return
        if isinstance(self.audio, FileInput):
            return  # a file is played once
        spec = str(self.params["input"])
        rate = float(self.params["sample_rate"]) or None
        try:
            audio = open_input(spec, clock=self.now, samplerate=rate)
            audio.start(lambda samples, stamp: self.blocks.put((samples, stamp)), self._on_end)
        except AudioInputError as error:
            if self.audio is None or self.audio.error != str(error):
                self.get_logger().error(f"parameter input: {error}")
            self.audio = _Failed(str(error))
            return
        self.audio = audio
        self.get_logger().info(f"listening to {audio.name}")

    def _on_end(self) -> None:
        audio = self.audio
        if audio is not None and audio.error:
            self.get_logger().error(f"parameter input: {audio.error}; the robot goes to rest")
        else:
            self.get_logger().info("the input ended; the robot goes to rest")
        self.blocks.put(None)

    def _work(self) -> None:
        clock = StreamClock()
        while True:
            item = self.blocks.get()
            if item is None:  # the input stopped: no beat any more, and the next stream is heard afresh
                self._publish_lost()
                clock, self.tracker = StreamClock(), OnlineBeatTracker()
                continue
            samples, stamp = item
            stream_start = clock.start_of(samples.size, stamp)
            try:
                events = self.tracker.push(samples)
            except Exception as error:  # noqa: BLE001 - tracking fails for this stream, the node stays up
                self.get_logger().error(f"tracking stopped: {type(error).__name__}: {error}")
                self._publish_lost()
                continue
            for event in events:
                if isinstance(event, LiveBar):
                    self.bar_pub.publish(bar_msg(event, _ns(event.start + stream_start), _ns(event.end + stream_start)))
                else:
                    self.last = event
                    self.prediction_pub.publish(prediction_msg(event, _ns(event.time + stream_start),
                                                               _ns(event.issued + stream_start)))

    def _publish_lost(self) -> None:
        now = self.now()
        self.prediction_pub.publish(prediction_msg(no_beat(self.last, now), _ns(now), _ns(now)))


class _Failed(AudioInput):
    """An input that could not be opened (so the timer tries again)."""

    def __init__(self, error: str) -> None:
        super().__init__()
        self.error = error
        self.finished.set()

    @property
    def name(self) -> str:
        return "(failed)"


def _ns(seconds: float) -> int:
    return int(round(seconds * 1e9))


def _stop_audio(node: MusicListenerNode) -> None:
    if node.audio is not None and not isinstance(node.audio, _Failed):
        node.audio.stop()


def main(args: list[str] | None = None) -> None:
    run(MusicListenerNode, args, on_exit=_stop_audio)

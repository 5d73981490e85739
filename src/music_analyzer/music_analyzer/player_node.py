"""Node music_player: plays the song so its first sample sounds at the plan's start stamp (less
``latency_offset``), and publishes /music/beat at each beat. ``audio_output`` names the sound
device (playback.DevicePlayback); with "null" (the default), or where the device cannot be
opened (the reason is logged), it keeps time without sound."""

from __future__ import annotations

import threading

from builtin_interfaces.msg import Time
from rclpy.node import Node
from rclpy.time import Time as RosTime

from dance_interfaces.msg import Beat, DancePlan
from dance_interfaces.msg import MusicAnalysis as MusicAnalysisMsg
from dance_nodes.parameters import MUSIC_PLAYER
from dance_nodes.qos import latched
from dance_nodes.schema import ParameterError, declare
from dance_nodes.spin import run
from music_analyzer.errors import AnalysisError
from music_analyzer.playback import DevicePlayback, play_file
from music_analyzer.player import BeatClock

LATCHED = latched()


class MusicPlayerNode(Node):
    def __init__(self) -> None:
        super().__init__("music_player")
        try:
            self.params = declare(self, MUSIC_PLAYER)
        except ParameterError as error:
            raise SystemExit(str(error)) from None
        self.analysis: MusicAnalysisMsg | None = None
        self.pending: DancePlan | None = None
        self.clock_: BeatClock | None = None
        self.playback: DevicePlayback | None = None
        self.beat_pub = self.create_publisher(Beat, "/music/beat", 10)
        self.create_subscription(MusicAnalysisMsg, "/music/analysis", self.on_analysis, LATCHED)
        self.create_subscription(DancePlan, "/dance/plan", self.on_plan, LATCHED)
        self.create_timer(0.005, self.tick)

    def on_analysis(self, msg: MusicAnalysisMsg) -> None:
        self.analysis = msg
        if self.pending is not None:  # both are latched: either may be delivered first
            plan, self.pending = self.pending, None
            self.on_plan(plan)

    def on_plan(self, plan: DancePlan) -> None:
        if self.analysis is None:
            self.get_logger().info("a plan arrived before the analysis; it plays when /music/analysis arrives")
            self.pending = plan
            return
        a = self.analysis
        start = RosTime.from_msg(plan.header.stamp).nanoseconds * 1e-9 - float(self.get_parameter("latency_offset").value)
        import numpy as np

        self.clock_ = BeatClock(
            beats=np.asarray(a.beats), downbeats=set(a.downbeats),
            segment_starts=np.array([s.start for s in a.segments]), segment_ends=np.array([s.end for s in a.segments]),
            labels=a.labels, start=start)
        self.get_logger().info(f"playing {plan.audio} from t={start:.3f}")
        device = str(self.get_parameter("audio_output").value)
        if device != "null":  # decoding takes a second or so: not in the executor's thread, which publishes the beats
            threading.Thread(target=self._sound, args=(device, plan.audio, start), name="playback", daemon=True).start()

    def _sound(self, device: str, path: str, start: float) -> None:
        if self.playback is not None:
            self.playback.stop()
        try:
            self.playback = play_file(device, path, start, clock=lambda: self.get_clock().now().nanoseconds * 1e-9)
        except AnalysisError as error:
            self.get_logger().error(f"{error}; keeping time without sound")
            return
        self.get_logger().info(f"sound on {self.playback.name} at {self.playback.sr} Hz")

    def tick(self) -> None:
        if self.clock_ is None:
            return
        now = self.get_clock().now().nanoseconds * 1e-9
        for index, song_time, downbeat, segment, label in self.clock_.due(now):
            stamp = self.clock_.start + song_time
            msg = Beat(index=index, downbeat=downbeat, segment_index=segment, label=label, song_time=song_time)
            msg.header.stamp = Time(sec=int(stamp), nanosec=int((stamp % 1) * 1e9))
            self.beat_pub.publish(msg)
        if self.playback is not None and self.playback.error:
            self.get_logger().error(f"{self.playback.error}; keeping time without sound")
            self.playback = None
        if self.clock_.finished:
            self.get_logger().info("song finished")
            self.clock_ = None


def main(args: list[str] | None = None) -> None:
    run(MusicPlayerNode, args)

"""Node music_analyzer: analyses ``audio_file`` and publishes /music/analysis once, latched."""

from __future__ import annotations

from rclpy.node import Node

from dance_interfaces.msg import MusicAnalysis as MusicAnalysisMsg
from dance_nodes.parameters import MUSIC_ANALYZER
from dance_nodes.qos import latched
from dance_nodes.schema import ParameterError, declare
from dance_nodes.spin import run
from music_analyzer.analysis import analyze
from music_analyzer.errors import AnalysisError
from music_analyzer.messages import to_msg

LATCHED = latched()


class MusicAnalyzerNode(Node):
    def __init__(self) -> None:
        super().__init__("music_analyzer")
        try:
            self.params = declare(self, MUSIC_ANALYZER)
        except ParameterError as error:
            raise SystemExit(str(error)) from None
        self.publisher = self.create_publisher(MusicAnalysisMsg, "/music/analysis", LATCHED)
        self.analyse()

    def analyse(self) -> None:
        audio = str(self.params["audio_file"])
        if not audio:
            self.get_logger().error("parameter audio_file is empty: set it to the song to analyse")
            return
        try:
            analysis = analyze(audio, int(self.params["n_clusters"]), int(self.params["beats_per_segment"]))
        except AnalysisError as error:
            self.get_logger().error(f"parameter audio_file: {error}")
            return
        msg = to_msg(analysis)
        msg.header.stamp = self.get_clock().now().to_msg()
        self.publisher.publish(msg)
        self.get_logger().info(f"{audio}: {analysis.tempo_bpm:.1f} BPM, structure {analysis.labels}")


def main(args: list[str] | None = None) -> None:
    run(MusicAnalyzerNode, args)

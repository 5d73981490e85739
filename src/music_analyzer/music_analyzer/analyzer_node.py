"""Node music_analyzer: analyses ``audio_file`` and publishes /music/analysis once, latched."""

from __future__ import annotations

import rclpy
from rcl_interfaces.msg import IntegerRange, ParameterDescriptor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from dance_interfaces.msg import MusicAnalysis as MusicAnalysisMsg
from music_analyzer.analysis import analyze
from music_analyzer.errors import AnalysisError
from music_analyzer.messages import to_msg

LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)


class MusicAnalyzerNode(Node):
    def __init__(self) -> None:
        super().__init__("music_analyzer")
        self.declare_parameter("audio_file", "", ParameterDescriptor(description="the song to analyse (wav, flac, ogg, mp3)"))
        self.declare_parameter("n_clusters", 0, ParameterDescriptor(
            description="structure clusters; 0 chooses automatically", integer_range=[IntegerRange(from_value=0, to_value=26, step=1)]))
        self.declare_parameter("beats_per_segment", 16, ParameterDescriptor(
            description="beats in one segment", integer_range=[IntegerRange(from_value=4, to_value=64, step=1)]))
        self.publisher = self.create_publisher(MusicAnalysisMsg, "/music/analysis", LATCHED)
        self.analyse()

    def analyse(self) -> None:
        audio = self.get_parameter("audio_file").value
        if not audio:
            self.get_logger().error("parameter audio_file is empty: set it to the song to analyse")
            return
        try:
            analysis = analyze(audio, int(self.get_parameter("n_clusters").value), int(self.get_parameter("beats_per_segment").value))
        except AnalysisError as error:
            self.get_logger().error(f"parameter audio_file: {error}")
            return
        msg = to_msg(analysis)
        msg.header.stamp = self.get_clock().now().to_msg()
        self.publisher.publish(msg)
        self.get_logger().info(f"{audio}: {analysis.tempo_bpm:.1f} BPM, structure {analysis.labels}")


def main(args: list[str] | None = None) -> None:
    rclpy.init(args=args)
    node = MusicAnalyzerNode()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()

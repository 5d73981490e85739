"""The bringup graph on real rclpy over DDS, nodes in separate processes."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import pytest
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from ros_graph import ROOT, select

LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
SONG = str(ROOT / "src" / "dance" / "dance" / "songs" / "default.ogg")


def wait_for(node: Any, predicate: Callable[[], bool], timeout: float) -> bool:
    executor = SingleThreadedExecutor(context=node.context)
    executor.add_node(node)
    deadline = time.monotonic() + timeout
    try:
        while time.monotonic() < deadline:
            if predicate():
                return True
            executor.spin_once(timeout_sec=0.1)
        return predicate()
    finally:
        executor.remove_node(node)


def test_analysis_crosses_to_the_planner_and_a_plan_comes_back(ros_graph: Any, ros_node: Any) -> None:
    from dance_interfaces.msg import DancePlan, MusicAnalysis

    plans: list[DancePlan] = []
    analyses: list[MusicAnalysis] = []
    ros_node.create_subscription(DancePlan, "/dance/plan", plans.append, LATCHED)
    ros_node.create_subscription(MusicAnalysis, "/music/analysis", analyses.append, LATCHED)
    ros_graph.start(select(["music_analyzer", "motion_library", "dance_planner"]), {"music": SONG})
    # both latched messages: the executor takes one callback a spin, so the plan can be taken before the analysis
    assert wait_for(ros_node, lambda: bool(plans) and bool(analyses), 90.0), {n: ros_graph.log(n)[-2000:] for n in ros_graph.processes}
    plan = plans[0]
    assert analyses[0].labels == "ABACABB"
    assert [s.label for s in plan.segments] == list(analyses[0].labels)
    assert all(s.clip for s in plan.segments) and plan.score > 0
    assert all(ros_graph.alive().values())


def test_no_plan_without_the_planner(ros_graph: Any, ros_node: Any) -> None:
    """The same graph without the receiving node: nothing arrives (the test above can fail)."""
    from dance_interfaces.msg import DancePlan, MusicAnalysis

    plans: list[DancePlan] = []
    analyses: list[MusicAnalysis] = []
    ros_node.create_subscription(DancePlan, "/dance/plan", plans.append, LATCHED)
    ros_node.create_subscription(MusicAnalysis, "/music/analysis", analyses.append, LATCHED)
    ros_graph.start(select(["music_analyzer", "motion_library"]), {"music": SONG})
    assert wait_for(ros_node, lambda: bool(analyses), 60.0)
    assert not wait_for(ros_node, lambda: bool(plans), 5.0)


@pytest.mark.parametrize("missing", ["/no/such/song.wav"])
def test_bad_song_is_reported_and_the_graph_keeps_running(ros_graph: Any, ros_node: Any, missing: str) -> None:
    ros_graph.start(select(["music_analyzer"]), {"music": missing})
    assert wait_for(ros_node, lambda: "no such file" in ros_graph.log("music_analyzer"), 30.0)
    assert ros_graph.alive()["music_analyzer"]


def test_driver_on_a_missing_port_says_so_and_retries(ros_graph: Any, ros_node: Any) -> None:
    ros_graph.start(select(["dynamixel_driver"], sim=False), {"port": "/dev/ttyNOPE7"})
    assert wait_for(ros_node, lambda: ros_graph.log("dynamixel_driver").count("serial port /dev/ttyNOPE7 does not exist") >= 2, 30.0), \
        ros_graph.log("dynamixel_driver")
    assert ros_graph.alive()["dynamixel_driver"]

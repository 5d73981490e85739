"""music_analyzer on real rclpy: the analysis is latched, so a subscriber that joins late still gets it."""

from __future__ import annotations

import time
from typing import Any

from ros_graph import select
from test_graph import LATCHED, SONG, wait_for


def test_a_late_joining_subscriber_gets_the_analysis(ros_graph: Any, ros_node: Any) -> None:
    from dance_interfaces.msg import MusicAnalysis

    ros_graph.start(select(["music_analyzer"]), {"music": SONG})
    deadline = time.monotonic() + 90.0
    while "structure" not in ros_graph.log("music_analyzer") and time.monotonic() < deadline:
        time.sleep(0.2)  # published before anybody listens
    assert "structure ABACABB" in ros_graph.log("music_analyzer"), ros_graph.log("music_analyzer")[-2000:]
    time.sleep(1.0)
    late: list[MusicAnalysis] = []
    ros_node.create_subscription(MusicAnalysis, "/music/analysis", late.append, LATCHED)
    assert wait_for(ros_node, lambda: bool(late), 20.0), "the latched analysis reaches a subscriber created after it was published"
    analysis = late[0]
    assert analysis.labels == "ABACABB" and len(analysis.segments) == 7 and len(analysis.feature_names) == 30
    assert len(analysis.beats) > 100 and analysis.beats_per_bar == 4

    volatile: list[MusicAnalysis] = []
    ros_node.create_subscription(MusicAnalysis, "/music/analysis", volatile.append, 10)
    wait_for(ros_node, lambda: bool(volatile), 3.0)
    assert not volatile, "a volatile late subscriber gets nothing: it is the latching that delivers"

"""music_player on real rclpy: it plays whichever of the latched plan and analysis comes first."""

from __future__ import annotations

import time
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

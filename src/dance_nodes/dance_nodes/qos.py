"""The QoS profiles of the workspace's topics (rclpy imported when asked for)."""

from __future__ import annotations

from typing import Any


def latched() -> Any:
    """Reliable, transient local, depth 1: a subscriber that joins late still gets the last message
    (the analysis, the plan, the trajectory)."""
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    return QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)

from __future__ import annotations

import os
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from ros_graph import Graph, ros_environment  # noqa: E402


@pytest.fixture(scope="session")
def domain_id() -> int:
    """One private ROS domain per test run (pid based, within the valid 1..101 range)."""
    return 1 + os.getpid() % 100


@pytest.fixture
def ros_graph(domain_id: int, tmp_path: Path) -> Iterator[Graph]:
    """Start nodes with ``ros_graph.start(select([...]), arguments)``; all are stopped after the test."""
    graph = Graph(domain_id, tmp_path)
    try:
        yield graph
    finally:
        graph.stop()


@pytest.fixture
def ros_node(domain_id: int) -> Iterator[object]:
    """An rclpy node in this process, on the graph's domain."""
    os.environ.update({k: v for k, v in ros_environment(domain_id).items() if k.startswith(("ROS_", "RMW_"))})
    import rclpy

    context = rclpy.context.Context()
    rclpy.init(context=context)
    node = rclpy.create_node(f"test_client_{os.getpid()}", context=context)
    try:
        yield node
    finally:
        node.destroy_node()
        rclpy.shutdown(context=context)

"""motion_library's services answer from another process, on real rclpy over DDS."""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from ros_graph import select


def call(node: Any, client: Any, request: Any, timeout: float = 30.0) -> Any:
    from rclpy.executors import SingleThreadedExecutor

    assert client.wait_for_service(timeout_sec=timeout), f"{client.srv_name} is not available"
    future = client.call_async(request)
    executor = SingleThreadedExecutor(context=node.context)
    executor.add_node(node)
    deadline = time.monotonic() + timeout
    while not future.done() and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.1)
    executor.remove_node(node)
    assert future.done(), "no answer"
    return future.result()


def test_list_clips_and_get_clip_answer(ros_graph: Any, ros_node: Any) -> None:
    from dance_interfaces.srv import GetClip, ListClips

    ros_graph.start(select(["motion_library"]), {})
    listing = call(ros_node, ros_node.create_client(ListClips, "/motion_library/list_clips"), ListClips.Request(), 60.0)
    names = [c.name for c in listing.clips]
    assert len(names) >= 40 and "wave_hello~mirrored" in names
    wave = next(c for c in listing.clips if c.name == "wave_hello")
    assert wave.n_beats == 16 and wave.native_tempo_bpm == 96 and wave.intensity > 0 and wave.density == wave.intensity / wave.span
    get = ros_node.create_client(GetClip, "/motion_library/get_clip")
    reply = call(ros_node, get, GetClip.Request(name="wave_hello", tempo_bpm=120.0, rate_hz=50.0))
    assert reply.success
    points = reply.trajectory.points
    last = points[-1].time_from_start
    assert abs(last.sec + last.nanosec * 1e-9 - 16 * 0.5) < 0.02, "16 beats at 120 BPM last 8 s"
    assert len(points) == 401 and len(reply.trajectory.joint_names) == 20
    mirrored = call(ros_node, get, GetClip.Request(name="wave_hello", tempo_bpm=120.0, rate_hz=50.0, mirrored=True))
    names_ = list(reply.trajectory.joint_names)
    left, right = names_.index("l_shoulder_roll"), names_.index("r_shoulder_roll")
    assert np.isclose(mirrored.trajectory.points[10].positions[right], -reply.trajectory.points[10].positions[left])
    missing = call(ros_node, get, GetClip.Request(name="moonwalk"))
    assert not missing.success and "no clip 'moonwalk'" in missing.message
    assert ros_graph.alive()["motion_library"]

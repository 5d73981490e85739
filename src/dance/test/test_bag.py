"""dance perform --bag: a rosbag2 folder with MCAP storage that rosbags' AnyReader and rclpy both read."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml

SONG = Path(__file__).resolve().parents[1] / "dance" / "songs" / "default.ogg"


def test_the_bag_holds_analysis_plan_trajectory_and_joint_states(tmp_path: Path) -> None:
    from rclpy.serialization import deserialize_message
    from rosbags.highlevel import AnyReader
    from sensor_msgs.msg import JointState
    from trajectory_msgs.msg import JointTrajectory

    from dance_interfaces.msg import DancePlan, MusicAnalysis

    bag = tmp_path / "dance_bag"
    result = subprocess.run([sys.executable, "-m", "dance.cli", "perform", str(SONG), "--duration", "4", "--bag", str(bag)],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    metadata = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert metadata["storage_identifier"] == "mcap"
    types = {"/music/analysis": MusicAnalysis, "/dance/plan": DancePlan, "/dance/trajectory": JointTrajectory, "/joint_states": JointState}
    messages: dict[str, list] = {topic: [] for topic in types}
    with AnyReader([bag]) as reader:
        assert {c.topic: c.msgtype for c in reader.connections} == {
            "/music/analysis": "dance_interfaces/msg/MusicAnalysis", "/dance/plan": "dance_interfaces/msg/DancePlan",
            "/dance/trajectory": "trajectory_msgs/msg/JointTrajectory", "/joint_states": "sensor_msgs/msg/JointState"}
        for connection, stamp, raw in reader.messages():
            plain = reader.deserialize(raw, connection.msgtype)  # rosbags' own CDR reader: exact sizes
            ours = deserialize_message(raw, types[connection.topic])
            messages[connection.topic].append((stamp, ours))
            if connection.topic == "/joint_states":
                assert list(plain.name) == list(ours.name) and np.allclose(plain.position, ours.position)
            if connection.topic == "/music/analysis":
                assert plain.labels == ours.labels and len(plain.segments) == len(ours.segments)
    (_, analysis), = messages["/music/analysis"]
    (plan_stamp, plan), = messages["/dance/plan"]
    assert analysis.audio.endswith("default.ogg") and len(analysis.segments) == len(analysis.labels)
    assert [s.label for s in plan.segments] == list(analysis.labels)
    states = messages["/joint_states"]
    assert len(states) > 300 and len(states[0][1].name) == 20, "the control rate for the 4 s and the settling"
    stamps = np.array([s for s, _ in states])
    assert np.all(np.diff(stamps) > 0) and abs(stamps[0] - plan_stamp) < 2e9
    (_, trajectory), = messages["/dance/trajectory"]
    assert list(trajectory.joint_names) == list(states[0][1].name)

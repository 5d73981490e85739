"""``dance perform --bag OUT``: the performance as a rosbag2 (MCAP storage) that ``ros2 bag play`` reads.

Topics, with the names and types of the live graph: /music/analysis (MusicAnalysis) and
/dance/plan (DancePlan), latched (transient local) and stamped at the start; /dance/trajectory
(JointTrajectory) the planned trajectory; /joint_states (JointState) the measured positions at
the control rate. Messages are the generated ROS classes serialised by rclpy (CDR); the
container and its metadata.yaml are written by the pure-Python ``rosbags`` library, since
rosbag2 itself does not install from wheels. Bag time is the music time plus ``BAG_EPOCH``.
"""

from __future__ import annotations

import shutil
import time
from pathlib import Path
from typing import Any

from dance_planner.planner import Plan
from music_analyzer.analysis import MusicAnalysis

INTERFACES = ("MusicSegment", "MusicAnalysis", "PlannedSegment", "DancePlan")


class BagError(RuntimeError):
    pass


def _interface_folder() -> Path:
    """share/dance_interfaces/msg of the install the generated Python package came from
    (<prefix>/lib/pythonX.Y/site-packages/dance_interfaces): no sourced environment needed."""
    import dance_interfaces

    folder = Path(dance_interfaces.__file__).absolute().parents[4] / "share" / "dance_interfaces" / "msg"
    if not folder.is_dir():
        raise BagError(f"{folder}: the dance_interfaces message definitions are not installed there (rebuild the workspace)")
    return folder


def _typestore() -> Any:
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    typestore = get_typestore(Stores.ROS2_JAZZY)
    share = _interface_folder()
    types: dict[str, Any] = {}
    for name in INTERFACES:
        types.update(get_types_from_msg((share / f"{name}.msg").read_text(), f"dance_interfaces/msg/{name}"))
    typestore.register(types)
    return typestore


def _qos(latched: bool) -> list[Any]:
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime

    never = QosTime(sec=0x7FFFFFFF, nsec=0xFFFFFFFF)
    return [Qos(QosHistory.KEEP_LAST, 1 if latched else 10, QosReliability.RELIABLE,
                QosDurability.TRANSIENT_LOCAL if latched else QosDurability.VOLATILE,
                never, never, QosLiveliness.AUTOMATIC, never, False)]


def write_bag(path: Path, analysis: MusicAnalysis, plan: Plan, performance: Any) -> None:
    """Write ``path`` (a rosbag2 folder; an existing one is replaced)."""
    from rclpy.serialization import serialize_message
    from rclpy.time import Time
    from rosbags.rosbag2 import StoragePlugin, Writer
    from sensor_msgs.msg import JointState

    from dance_planner.messages import plan_msg, trajectory_msg
    from music_analyzer.messages import to_msg

    if path.exists() and not (path / "metadata.yaml").exists():
        raise BagError(f"{path}: exists and is not a rosbag2 folder; choose another --bag path")
    shutil.rmtree(path, ignore_errors=True)
    typestore = _typestore()
    start = time.time()
    nanos = int(start * 1e9)
    analysis_msg = to_msg(analysis)
    trajectory = trajectory_msg(plan, start, plan.rate_hz)
    with Writer(path, version=8, storage_plugin=StoragePlugin.MCAP) as writer:
        def connection(topic: str, msgtype: str, latched: bool = False) -> Any:
            return writer.add_connection(topic, msgtype, typestore=typestore, offered_qos_profiles=_qos(latched))

        writer.write(connection("/music/analysis", "dance_interfaces/msg/MusicAnalysis", True), nanos, serialize_message(analysis_msg))
        writer.write(connection("/dance/plan", "dance_interfaces/msg/DancePlan", True), nanos, serialize_message(plan_msg(plan, start)))
        writer.write(connection("/dance/trajectory", "trajectory_msgs/msg/JointTrajectory", True),
                     int(Time.from_msg(trajectory.header.stamp).nanoseconds), serialize_message(trajectory))
        states = connection("/joint_states", "sensor_msgs/msg/JointState")
        names = list(plan.joint_names)
        for t, position in zip(performance.times, performance.measured):
            msg = JointState(name=names, position=position.tolist())
            stamp = int((start + float(t)) * 1e9)
            msg.header.stamp = Time(nanoseconds=stamp).to_msg()
            writer.write(states, stamp, serialize_message(msg))

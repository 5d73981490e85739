"""``dance perform --bag OUT``: the performance as a rosbag2 (MCAP storage) that ``ros2 bag play`` reads.

Topics, with the names and types of the live graph: /music/analysis (MusicAnalysis) and
/dance/plan (DancePlan), latched (transient local) and stamped at the start; /dance/trajectory
(JointTrajectory) the planned trajectory; /joint_states (JointState) the measured positions at
the control rate. The messages are built as the generated ROS classes (the nodes' own
converters), turned field by field into ``rosbags`` messages and serialised by rosbags (CDR),
so that rosbags' readers, ``ros2 bag`` and rclpy all read them; the container and its
metadata.yaml are written by rosbags too, since rosbag2 itself does not install from wheels.
Bag time is wall-clock time at the performance's start plus the music time.
"""

from __future__ import annotations

import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np

from dance.errors import BagError
from dance_planner.planner import Plan
from music_analyzer.analysis import MusicAnalysis

INTERFACES = ("MusicSegment", "MusicAnalysis", "PlannedSegment", "DancePlan", "BeatPrediction")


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


NUMPY_TYPES = {"double": "float64", "float": "float32", "int8": "int8", "uint8": "uint8", "int16": "int16", "uint16": "uint16",
               "int32": "int32", "uint32": "uint32", "int64": "int64", "uint64": "uint64", "octet": "uint8", "boolean": "bool"}


def to_rosbags(msg: Any, typestore: Any) -> Any:
    """The rosbags message equal to the generated ROS message ``msg`` (nested messages and
    sequences included: primitive sequences become numpy arrays of their type, as rosbags keeps them)."""
    module = type(msg).__module__.split(".")
    cls = typestore.types[f"{module[0]}/{module[1]}/{type(msg).__name__}"]
    values = {}
    for name, ros_type in msg.get_fields_and_field_types().items():
        value = getattr(msg, name)
        element = ros_type.split("<")[-1].rstrip(">").split("[")[0]
        if hasattr(value, "get_fields_and_field_types"):
            values[name] = to_rosbags(value, typestore)
        elif isinstance(value, (list, tuple)) and value and hasattr(value[0], "get_fields_and_field_types"):
            values[name] = [to_rosbags(v, typestore) for v in value]
        elif element in NUMPY_TYPES and (ros_type.startswith("sequence") or "[" in ros_type):
            values[name] = np.asarray(value, dtype=NUMPY_TYPES[element])
        elif isinstance(value, (list, tuple)):
            values[name] = list(value)
        else:
            values[name] = value
    return cls(**values)


def _qos(latched: bool) -> list[Any]:
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime

    never = QosTime(sec=0x7FFFFFFF, nsec=0xFFFFFFFF)
    return [Qos(QosHistory.KEEP_LAST, 1 if latched else 10, QosReliability.RELIABLE,
                QosDurability.TRANSIENT_LOCAL if latched else QosDurability.VOLATILE,
                never, never, QosLiveliness.AUTOMATIC, never, False)]


def write_bag(path: Path, analysis: MusicAnalysis, plan: Plan, performance: Any) -> None:
    """Write ``path`` (a rosbag2 folder; an existing one is replaced)."""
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

        def write(conn: Any, stamp: int, msg: Any) -> None:
            writer.write(conn, stamp, typestore.serialize_cdr(to_rosbags(msg, typestore), conn.msgtype))

        write(connection("/music/analysis", "dance_interfaces/msg/MusicAnalysis", True), nanos, analysis_msg)
        write(connection("/dance/plan", "dance_interfaces/msg/DancePlan", True), nanos, plan_msg(plan, start))
        write(connection("/dance/trajectory", "trajectory_msgs/msg/JointTrajectory", True),
              int(Time.from_msg(trajectory.header.stamp).nanoseconds), trajectory)
        states = connection("/joint_states", "sensor_msgs/msg/JointState")
        names = list(plan.joint_names)
        for t, position in zip(performance.times, performance.measured):
            msg = JointState(name=names, position=position.tolist())
            stamp = int((start + float(t)) * 1e9)
            msg.header.stamp = Time(nanoseconds=stamp).to_msg()
            write(states, stamp, msg)


def write_live_bag(path: Path, run: Any, joint_names: tuple[str, ...]) -> None:
    """``dance live --bag``: /joint_states (measured) and /music/beat_prediction (every
    prediction, at the time it was made). Bag time zero is the instant the input's first sample
    played (music time 0; the first message is the first control tick after it, within 10 ms),
    so the bag is scored against the input file's true beats directly."""
    from rclpy.time import Time
    from rosbags.rosbag2 import StoragePlugin, Writer
    from sensor_msgs.msg import JointState

    from music_analyzer.messages import prediction_msg

    if path.exists() and not (path / "metadata.yaml").exists():
        raise BagError(f"{path}: exists and is not a rosbag2 folder; choose another --bag path")
    shutil.rmtree(path, ignore_errors=True)
    typestore = _typestore()
    start = time.time() - float(run.times[-1]) if run.times.size else time.time()

    def nanos(music_time: float) -> int:
        return int((start + music_time) * 1e9)

    with Writer(path, version=8, storage_plugin=StoragePlugin.MCAP) as writer:
        def connection(topic: str, msgtype: str) -> Any:
            return writer.add_connection(topic, msgtype, typestore=typestore, offered_qos_profiles=_qos(False))

        def write(conn: Any, stamp: int, msg: Any) -> None:
            writer.write(conn, stamp, typestore.serialize_cdr(to_rosbags(msg, typestore), conn.msgtype))

        states = connection("/joint_states", "sensor_msgs/msg/JointState")
        predictions = connection("/music/beat_prediction", "dance_interfaces/msg/BeatPrediction")
        events = [(nanos(float(t)), 0, k) for k, t in enumerate(run.times) if t >= 0]
        events += [(nanos(p.issued), 1, k) for k, p in enumerate(run.predictions) if p.issued >= 0]
        for stamp, kind, k in sorted(events):
            if kind == 0:
                msg = JointState(name=list(joint_names), position=run.measured[k].tolist())
                msg.header.stamp = Time(nanoseconds=stamp).to_msg()
                write(states, stamp, msg)
            else:
                p = run.predictions[k]
                write(predictions, stamp, prediction_msg(p, nanos(p.time), nanos(p.issued)))

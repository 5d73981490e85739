"""Node online_planner: the live choreography, from the music_listener's beats and bars.

Subscribes /music/beat_prediction (each next beat, stamped with the time it will sound) and
/music/live_bar (each bar heard); on every prediction it publishes the re-timed rest of the
dance on /dance_controller/joint_trajectory (header stamp = start time, a moment ahead), which
the driver lets replace the tail of the running trajectory. A prediction with ``has_beat``
false (the music stopped, the beat was lost) brings the robot to rest within two bars.
The current pose is the last /joint_states.
"""

from __future__ import annotations

import threading

import numpy as np
from rclpy.node import Node
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory

from dance_description import load_robot
from dance_interfaces.msg import BeatPrediction as BeatPredictionMsg
from dance_interfaces.msg import LiveBar as LiveBarMsg
from dance_nodes.parameters import ONLINE_PLANNER
from dance_nodes.qos import latched
from dance_nodes.schema import ParameterError, declare
from dance_nodes.spin import run
from dance_planner.clips_client import ClipsClient
from dance_planner.errors import PlanningError
from dance_planner.messages import joint_trajectory_msg
from dance_planner.online import OnlineChoreographer
from dance_planner.problem import CRITERIA


def _seconds(stamp: object) -> float:
    return float(stamp.sec) + float(stamp.nanosec) * 1e-9  # type: ignore[attr-defined]


class OnlinePlannerNode(Node):
    def __init__(self) -> None:
        super().__init__("online_planner")
        try:
            self.params = declare(self, ONLINE_PLANNER)
        except ParameterError as error:
            raise SystemExit(str(error)) from None
        self.robot = load_robot(str(self.params["robot"]))
        self.clips = ClipsClient(self, self.robot)
        self.lock = threading.Lock()
        self.choreographer: OnlineChoreographer | None = None
        self.current = self.robot.joints.rest.copy()
        self.trajectory_pub = self.create_publisher(JointTrajectory, "/dance_controller/joint_trajectory", latched())
        self.create_subscription(JointState, "/joint_states", self.on_joint_states, 10)
        self.create_subscription(BeatPredictionMsg, "/music/beat_prediction", self.on_prediction, 10)
        self.create_subscription(LiveBarMsg, "/music/live_bar", self.on_bar, 10)
        self.fetcher = threading.Thread(target=self._fetch, name="online-planner-clips", daemon=True)
        self.fetcher.start()

    def now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _fetch(self) -> None:
        try:
            fetched = self.clips.fetch()
        except PlanningError as error:
            self.get_logger().error(f"cannot dance live: {error}")
            return
        weights = {c: float(self.get_parameter(f"weights.{c}").value) for c in CRITERIA}
        choreographer = OnlineChoreographer(fetched.entries, self.robot, weights,
                                            float(self.params["trajectory_rate_hz"]))
        with self.lock:
            self.choreographer = choreographer
        self.get_logger().info(f"ready: {len(fetched.entries)} clips")

    def on_joint_states(self, msg: JointState) -> None:
        names = list(msg.name)
        if len(msg.position) != len(names):
            return
        with self.lock:
            for i, name in enumerate(self.robot.joints.names):
                if name in names:
                    self.current[i] = msg.position[names.index(name)]

    def on_bar(self, msg: LiveBarMsg) -> None:
        with self.lock:
            if self.choreographer is not None:
                self.choreographer.hear_bar(_seconds(msg.header.stamp), msg.tempo_bpm, np.asarray(msg.features, dtype=float),
                                            msg.loudness_db, msg.onsets_per_second)

    def on_prediction(self, msg: BeatPredictionMsg) -> None:
        with self.lock:
            if self.choreographer is None:
                return
            beat = _seconds(msg.header.stamp) + float(self.get_parameter("latency_offset").value)
            now = self.now()
            if msg.has_beat and beat < now:
                self.get_logger().warning(f"a beat prediction arrived {1000 * (now - beat):.0f} ms after its beat: the "
                                          "listener or the network is falling behind", throttle_duration_sec=5.0)
            trajectory = self.choreographer.on_beat(beat, msg.index, msg.bar_position,
                                                    msg.beats_per_bar, msg.tempo_bpm, msg.has_beat, now,
                                                    self.current.copy())
        if trajectory is not None and trajectory.times.size > 1:
            self.trajectory_pub.publish(joint_trajectory_msg(trajectory))


def main(args: list[str] | None = None) -> None:
    run(OnlinePlannerNode, args)

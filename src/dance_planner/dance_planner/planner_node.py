"""Node dance_planner: analysis in; plan (latched) and trajectory out, a lead time ahead.

The trajectory is always published, latched, on /dance/trajectory for observers (plots, bags).
It reaches the executor by ``execution``: ``topic`` publishes it, latched, on
/dance_controller/joint_trajectory (a driver that starts late still gets it); ``action`` sends it
as an ExecuteTrajectory goal and logs the feedback and the outcome (a driver that is not up
within the lead time gets the topic instead, with a warning).
"""

from __future__ import annotations

import threading

import rclpy
from rclpy.action import ActionClient
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.node import Node
from trajectory_msgs.msg import JointTrajectory

from dance_description import load_robot
from dance_interfaces.action import ExecuteTrajectory
from dance_interfaces.msg import DancePlan
from dance_interfaces.msg import MusicAnalysis as MusicAnalysisMsg
from dance_nodes.parameters import DANCE_PLANNER
from dance_nodes.qos import latched
from dance_nodes.schema import ParameterError, declare
from dance_nodes.spin import run
from dance_planner.clips_client import ClipsClient
from dance_planner.errors import PlanningError
from dance_planner.messages import plan_msg, trajectory_msg
from dance_planner.physics_check import plan_standing
from dance_planner.planner import ClipSource, plan_dance
from dance_planner.problem import CRITERIA
from motion_library.motion_graph import with_compositions
from music_analyzer.messages import from_msg

LATCHED = latched()
EXECUTE_ACTION = "/dance_controller/execute_trajectory"
OUTCOMES = {ExecuteTrajectory.Result.SUCCEEDED: "succeeded", ExecuteTrajectory.Result.REJECTED: "rejected",
            ExecuteTrajectory.Result.ABORTED: "aborted", ExecuteTrajectory.Result.PREEMPTED: "preempted"}


class DancePlannerNode(Node):
    def __init__(self) -> None:
        super().__init__("dance_planner")
        group = ReentrantCallbackGroup()
        try:
            self.params = declare(self, DANCE_PLANNER)
        except ParameterError as error:
            raise SystemExit(str(error)) from None
        self.execution = str(self.params["execution"])
        self.robot = load_robot(str(self.params["robot"]))
        self.clips = ClipsClient(self, self.robot, group)
        self.plan_pub = self.create_publisher(DancePlan, "/dance/plan", LATCHED)
        self.trajectory_pub = self.create_publisher(JointTrajectory, "/dance_controller/joint_trajectory", LATCHED)
        self.observed_pub = self.create_publisher(JointTrajectory, "/dance/trajectory", LATCHED)
        self.action_client = ActionClient(self, ExecuteTrajectory, EXECUTE_ACTION, callback_group=group)
        self.last_feedback_log = 0.0
        self.create_subscription(MusicAnalysisMsg, "/music/analysis", self.on_analysis, LATCHED, callback_group=group)
        self.lock = threading.Lock()

    def on_analysis(self, msg: MusicAnalysisMsg) -> None:
        with self.lock:  # a new analysis replans; one plan at a time
            try:
                analysis = from_msg(msg)
                weights = {c: float(self.get_parameter(f"weights.{c}").value) for c in CRITERIA}
                clips: ClipSource = self.clips.fetch()
                composed = int(self.get_parameter("motion_graph_clips").value)
                if composed:
                    clips = with_compositions(clips.entries, clips.robot, composed)
                solver = str(self.get_parameter("solver").value)
                if bool(self.get_parameter("physics_check").value):
                    standing = plan_standing(analysis, clips, weights, solver=solver)
                    plan = standing.plan
                    if standing.summary():
                        self.get_logger().warning(standing.summary())
                else:
                    plan = plan_dance(analysis, clips, weights, solver=solver)
            except PlanningError as error:
                self.get_logger().error(f"cannot plan {msg.audio}: {error}")
                return
            lead_time = float(self.get_parameter("lead_time").value)
            start = self.get_clock().now().nanoseconds * 1e-9 + lead_time
            trajectory = trajectory_msg(plan, start, float(self.get_parameter("trajectory_rate_hz").value))
            self.observed_pub.publish(trajectory)
            self.plan_pub.publish(plan_msg(plan, start))
            self.get_logger().info(f"plan {plan.solver} E={plan.score:.3f}: {' '.join(s.clip for s in plan.segments)}")
            self.execute(trajectory, lead_time)

    def execute(self, trajectory: JointTrajectory, lead_time: float) -> None:
        if self.execution == "action":
            if self.action_client.wait_for_server(timeout_sec=0.5 * lead_time):
                future = self.action_client.send_goal_async(ExecuteTrajectory.Goal(trajectory=trajectory),
                                                            feedback_callback=self.on_feedback)
                future.add_done_callback(self.on_goal_response)
                return
            self.get_logger().warning(f"no {EXECUTE_ACTION} server within {0.5 * lead_time:.1f} s: "
                                      "publishing the trajectory on the topic instead")
        self.trajectory_pub.publish(trajectory)

    def on_goal_response(self, future: rclpy.task.Future) -> None:
        handle = future.result()
        if handle is None or not handle.accepted:
            self.get_logger().error("the executor refused the dance goal")
            return
        handle.get_result_async().add_done_callback(self.on_result)

    def on_feedback(self, message: ExecuteTrajectory.Impl.FeedbackMessage) -> None:
        feedback = message.feedback
        now = self.get_clock().now().nanoseconds * 1e-9
        if now - self.last_feedback_log >= 5.0:
            self.last_feedback_log = now
            self.get_logger().info(f"dance {100 * feedback.progress:.0f} % done, tracking error {feedback.tracking_error_max:.3f} rad")

    def on_result(self, future: rclpy.task.Future) -> None:
        result = future.result().result
        log = self.get_logger().info if result.outcome == ExecuteTrajectory.Result.SUCCEEDED else self.get_logger().error
        log(f"dance {OUTCOMES.get(result.outcome, str(result.outcome))}: {result.message}")


def main(args: list[str] | None = None) -> None:
    run(DancePlannerNode, args, threads=2)

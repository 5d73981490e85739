"""The ROS interface shared by mujoco_sim and dynamixel_driver: one DriverInterface over any
control loop (control_server.Control), which the nodes run in a process of their own
(control_process.py), so that nothing in the node's process (DDS, its threads, the garbage
collector) can hold up the servos.

It subscribes dance_controller/joint_trajectory (header stamp = start time), serves the
dance_controller/execute_trajectory action (the same, with feedback and an outcome), publishes
/joint_states (stamped with each control tick's time) and /diagnostics, and serves
dance_controller/set_torque (std_srvs/SetBool: torque off only after moving to the rest pose)
and dance_controller/stop (std_srvs/Trigger: brake and hold). A thread of its own reads the
loop's reports and publishes them; the action's outcome rules are goals.Goal's over the reports'
status; a lost bus is retried every ``RECOVER_PERIOD`` s. The trajectory subscription runs in
the node's default callback group, diagnostics and reconnection in one of their own, the services
in another, goals in threads of their own. A trajectory on the topic is read from its message
with Python's garbage collector paused: a whole song's dance arrives as one message of tens of
thousands of points, and the collections its objects set off would hold the node up.
"""

from __future__ import annotations

import queue
import threading
import time
from typing import Any, Protocol

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.action import ActionServer, CancelResponse
from rclpy.action.server import ServerGoalHandle
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.node import Node
from rclpy.serialization import deserialize_message
from rclpy.time import Time
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_srvs.srv import SetBool, Trigger
from trajectory_msgs.msg import JointTrajectory

from dance_description import RobotDescription
from dance_interfaces.action import ExecuteTrajectory
from dance_nodes.qos import latched
from servo_driver.control_server import Control, Event
from servo_driver.controller import collection_paused
from servo_driver.errors import BackendError, TrajectoryRejected
from servo_driver.goals import Goal, Outcome
from servo_driver.trajectory import Trajectory


class Reports(Protocol):
    """Where a control loop puts its reports: a queue.SimpleQueue, a multiprocessing Queue."""

    def get(self, block: bool = True, timeout: float | None = None) -> Any: ...


LATCHED = latched()
RECOVER_PERIOD = 0.5  # s between reconnection attempts
FEEDBACK_PERIOD = 0.1  # s between action feedback messages


def trajectory_from_msg(msg: JointTrajectory) -> Trajectory:
    """The message as a Trajectory; numpy reads each point's arrays whole (a whole song's dance has
    tens of thousands of points). Raises TrajectoryRejected when the points' positions differ in number."""
    points = msg.points
    times = np.fromiter((p.time_from_start.sec + p.time_from_start.nanosec * 1e-9 for p in points), float, len(points))
    widths = [len(p.positions) for p in points]
    if len(set(widths)) > 1:
        ragged = next(k for k, w in enumerate(widths) if w != widths[0])
        raise TrajectoryRejected(f"point {ragged} has {widths[ragged]} positions, point 0 has {widths[0]}: expected one position a joint")
    positions = _rows([p.positions for p in points], widths[0] if widths else len(msg.joint_names))
    has_velocity = bool(points) and all(len(p.velocities) == len(msg.joint_names) for p in points)
    velocities = _rows([p.velocities for p in points], len(msg.joint_names)) if has_velocity else None
    return Trajectory(tuple(msg.joint_names), times, positions, velocities, Time.from_msg(msg.header.stamp).nanoseconds * 1e-9)


def _rows(arrays: list[Any], width: int) -> np.ndarray:
    if not arrays:
        return np.zeros((0, width))
    return np.concatenate([np.asarray(a, dtype=float) for a in arrays]).reshape(len(arrays), width)


class DriverInterface:
    def __init__(self, node: Node, control: Control, reports: Reports, robot: RobotDescription,
                 publish_clock: bool = False) -> None:
        """``reports``: where ``control`` puts its TickReport and Event records."""
        self.node, self.control, self.reports, self.robot = node, control, reports, robot
        self.lock = threading.Lock()  # goals and acceptances
        self.goals: list[Goal] = []
        # submitted at acceptance, in acceptance order: execute callbacks run in threads of their
        # own and may start in either order, so submitting there could let an older goal replace a newer
        self.accepted: dict[bytes, Goal | str] = {}
        self.control_lost = False
        self.joint_pub = node.create_publisher(JointState, "/joint_states", 10)
        self.diagnostics_pub = node.create_publisher(DiagnosticArray, "/diagnostics", 10)
        # the simulator's time for nodes run with use_sim_time:=true (mujoco_sim's publish_clock)
        self.clock_pub = node.create_publisher(Clock, "/clock", 10) if publish_clock else None
        services = MutuallyExclusiveCallbackGroup()
        housekeeping = MutuallyExclusiveCallbackGroup()
        self.handles = [
            # raw: the message is read in on_trajectory, with the garbage collector paused
            node.create_subscription(JointTrajectory, "dance_controller/joint_trajectory", self.on_trajectory, LATCHED, raw=True),
            # services in their own group: a burst of trajectories in the default group must not hold them up
            node.create_service(SetBool, "dance_controller/set_torque", self.on_torque, callback_group=services),
            node.create_service(Trigger, "dance_controller/stop", self.on_stop, callback_group=services),
            # diagnostics and reconnection in a group of their own, so that a burst of trajectories
            # in the default group does not hold them up
            node.create_timer(1.0, self.publish_diagnostics, callback_group=housekeeping),
            node.create_timer(RECOVER_PERIOD, self.try_recover, callback_group=housekeeping),
        ]
        self.action_server = ActionServer(node, ExecuteTrajectory, "dance_controller/execute_trajectory",
                                          execute_callback=self.execute_goal, handle_accepted_callback=self.accept_goal,
                                          cancel_callback=lambda _: CancelResponse.ACCEPT,
                                          callback_group=ReentrantCallbackGroup())
        self.halt = threading.Event()
        self.publisher = threading.Thread(target=self._publish_reports, name=f"{node.get_name()}-reports", daemon=True)
        self.publisher.start()

    def destroy(self) -> None:
        self.halt.set()
        self.publisher.join(timeout=5.0)
        self.action_server.destroy()
        destroyers: dict[str, Any] = {"Subscription": self.node.destroy_subscription, "Service": self.node.destroy_service,
                                      "Timer": self.node.destroy_timer}
        for handle in self.handles:
            destroyers[type(handle).__name__](handle)
        self.node.destroy_publisher(self.joint_pub)
        self.node.destroy_publisher(self.diagnostics_pub)
        if self.clock_pub is not None:
            self.node.destroy_publisher(self.clock_pub)

    @staticmethod
    def now() -> float:
        return time.time()  # the control loop's clock

    def on_trajectory(self, data: bytes) -> None:
        """A serialized JointTrajectory, read here (a whole song's points take a few hundred ms)
        and handed to the control loop."""
        try:
            with collection_paused():
                trajectory = trajectory_from_msg(deserialize_message(data, JointTrajectory))
            goal = self.control.submit(trajectory)
        except TrajectoryRejected as error:
            self.node.get_logger().error(f"trajectory rejected, holding the pose: {error}")
            return
        except BackendError as error:
            self.node.get_logger().error(f"trajectory refused: {error}")
            return
        self.node.get_logger().info(f"trajectory of {goal.duration:.1f} s starts in {goal.start_time - self.now():.2f} s")

    def accept_goal(self, handle: ServerGoalHandle) -> None:
        # submitted under the lock: goals replace each other in the order they take it
        with self.lock:
            try:
                goal = self.control.submit(trajectory_from_msg(handle.request.trajectory))
                self.goals.append(goal)
                submission: Goal | str = goal
            except TrajectoryRejected as error:
                submission = f"trajectory rejected, holding the pose: {error}"
            except BackendError as error:
                submission = f"trajectory refused: {error}"
            self.accepted[bytes(handle.goal_id.uuid)] = submission
        handle.execute()

    def execute_goal(self, handle: ServerGoalHandle) -> ExecuteTrajectory.Result:
        result = ExecuteTrajectory.Result()
        with self.lock:
            goal = self.accepted.pop(bytes(handle.goal_id.uuid))
        if isinstance(goal, str):
            result.outcome, result.message = Outcome.REJECTED, goal
            handle.abort()
            return result
        try:
            while True:
                now = self.now()
                if handle.is_cancel_requested:
                    self._stop_quietly()
                    verdict: tuple[Outcome, str] | None = (Outcome.PREEMPTED, "canceled: braking and holding the pose")
                else:
                    try:
                        status = self.control.status()
                        verdict = goal.outcome(status, now)
                    except BackendError as error:
                        verdict = (Outcome.ABORTED, str(error))
                if verdict is not None:
                    break
                feedback = ExecuteTrajectory.Feedback(progress=goal.progress(now), time_from_start=max(0.0, now - goal.start_time),
                                                      tracking_error_rms=status.tracking_error_rms,
                                                      tracking_error_max=status.tracking_error_max)
                handle.publish_feedback(feedback)
                time.sleep(FEEDBACK_PERIOD)
        finally:
            with self.lock:
                self.goals.remove(goal)
        result.outcome, result.message = verdict
        result.tracking_error_max = goal.tracking_error_max
        if verdict[0] == Outcome.SUCCEEDED:
            handle.succeed()
        elif handle.is_cancel_requested:
            handle.canceled()
        else:
            handle.abort()
        return result

    def on_torque(self, request: SetBool.Request, response: SetBool.Response) -> SetBool.Response:
        try:
            response.message = self.control.set_torque(bool(request.data))
            response.success = True
        except BackendError as error:
            response.success, response.message = False, str(error)
        return response

    def on_stop(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        try:
            self.control.stop()
            response.success, response.message = True, "braking and holding the current pose"
        except BackendError as error:
            response.success, response.message = False, str(error)
        return response

    def _stop_quietly(self) -> None:
        try:
            self.control.stop()
        except BackendError as error:
            self.node.get_logger().error(f"stop failed: {error}")

    def _publish_reports(self) -> None:
        """Publish each report of the control loop, in order; a report that waited (the node's
        process was held up) keeps its tick's stamp."""
        names = list(self.robot.joints.names)
        logger = self.node.get_logger()
        while not self.halt.is_set():
            try:
                report = self.reports.get(timeout=0.2)
            except queue.Empty:
                if not self.control.alive and not self.control_lost:
                    self.control_lost = True
                    logger.error("the control loop's process has ended: the servos hold their last goal; restart the driver")
                continue
            except (EOFError, OSError):
                self.halt.wait(0.2)
                continue
            if isinstance(report, Event):
                if report.level == "info":  # one call a severity: rclpy's logger holds a call site to one
                    logger.info(report.message)
                elif report.level == "warning":
                    logger.warning(report.message)
                else:
                    logger.error(report.message)
                continue
            with self.lock:
                for goal in self.goals:
                    goal.observe(report.status)
            if self.clock_pub is not None:
                self.clock_pub.publish(Clock(clock=Time(seconds=report.backend_time).to_msg()))
            msg = JointState(name=names, position=report.position.tolist(), velocity=report.velocity.tolist(),
                             effort=report.effort.tolist())
            msg.header.stamp = Time(seconds=report.stamp).to_msg()
            self.joint_pub.publish(msg)

    def try_recover(self) -> None:
        try:
            self.control.try_recover()
        except BackendError:
            pass  # an inactive loop or a lost process: /diagnostics says which

    def publish_diagnostics(self) -> None:
        self.diagnostics_pub.publish(self._diagnostics())

    def _diagnostics(self) -> DiagnosticArray:
        array = DiagnosticArray()
        array.header.stamp = self.node.get_clock().now().to_msg()
        name = self.node.get_name()
        try:
            snapshot = self.control.diagnostics()
        except BackendError as error:
            array.status.append(DiagnosticStatus(level=DiagnosticStatus.ERROR, name=f"{name}: robot", message=str(error),
                                                 values=[KeyValue(key="commanding", value="stopped")]))
            return array
        for servo in snapshot.health:
            level = DiagnosticStatus.ERROR if servo.error_bits else DiagnosticStatus.OK
            array.status.append(DiagnosticStatus(
                level=level, name=f"{name}: {servo.joint}", hardware_id=servo.joint,
                message="error bits set" if servo.error_bits else "ok",
                values=[KeyValue(key="temperature", value=f"{servo.temperature:.1f}"),
                        KeyValue(key="voltage", value=f"{servo.voltage:.1f}"),
                        KeyValue(key="error_bits", value=str(servo.error_bits)),
                        KeyValue(key="communication_errors", value=str(servo.communication_errors))]))
        status = snapshot.status
        # ERROR while a fault stops commanding; WARN once faults were seen; else OK
        level = DiagnosticStatus.ERROR if status.stopped else DiagnosticStatus.WARN if snapshot.recent_messages else DiagnosticStatus.OK
        array.status.append(DiagnosticStatus(
            level=level, name=f"{name}: robot", message="; ".join(snapshot.recent_messages) or "ok",
            values=[KeyValue(key="tracking_error_rms", value=f"{status.tracking_error_rms:.4f}"),
                    KeyValue(key="safety_interventions", value=str(snapshot.safety_interventions)),
                    KeyValue(key="control_stalls", value=str(snapshot.control_stalls)),
                    KeyValue(key="commanding", value="stopped" if status.stopped else "on")]))
        return array


THREADS = 8  # a driver node's executor threads: goals hold a thread each while they run; the timers need theirs

"""The ROS interface shared by mujoco_sim and dynamixel_driver: one DriverInterface over any Backend.

It subscribes dance_controller/joint_trajectory (header stamp = start time), serves the
dance_controller/execute_trajectory action (the same, with feedback and an outcome), runs the
executor at ``control_rate`` Hz, publishes /joint_states and /diagnostics, and serves
dance_controller/set_torque (std_srvs/SetBool: torque off only after moving to the rest pose)
and dance_controller/stop (std_srvs/Trigger: brake and hold). The per-tick rules are the core's
(controller.ControlLoop), the action's outcome rules too (goals.Goal); a lost bus is retried
every ``RECOVER_PERIOD`` s. The control loop runs in a thread of its own, paced by the monotonic
clock, as ros2_control's controller manager runs its update loop: an rclpy timer in a
multi-threaded executor is at times not called for 0.3 to 2.5 s while nothing else runs (on a
small machine whose cores are busy in bursts), and the robot's motion stalls with it. The trajectory
subscription runs in the node's default callback group, diagnostics and reconnection in one of
their own, the services in another, goals in threads of their own; all take ``lock`` to touch the
executor or the backend. A trajectory on the topic is read from its message before the lock is taken, with
Python's garbage collector paused: a whole song's dance arrives as one message of tens of
thousands of points, and the collections its objects set off would hold the control thread up.
"""

from __future__ import annotations

import threading
import time
from typing import Any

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
from servo_driver.backend import Backend
from servo_driver.controller import ControlLoop, collection_paused, run_every
from servo_driver.errors import BackendError, TrajectoryRejected
from servo_driver.executor import TrajectoryExecutor
from servo_driver.goals import Goal, Outcome
from servo_driver.trajectory import Trajectory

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
    def __init__(self, node: Node, backend: Backend, robot: RobotDescription, rate: float, publish_clock: bool = False,
                 paced: bool = True) -> None:
        """``paced``: the control loop ticks in a thread of its own (False: the caller calls ``tick``)."""
        self.node, self.backend, self.robot = node, backend, robot
        state = backend.read_states()
        self.executor = TrajectoryExecutor(robot.joints, rate, initial=state.position)
        self.loop = ControlLoop(backend, self.executor)
        self.lock = threading.Lock()
        self.goals: list[Goal] = []
        # submitted at acceptance, in acceptance order: execute callbacks run in threads of their
        # own and may start in either order, so submitting there could let an older goal replace a newer
        self.accepted: dict[bytes, Goal | str] = {}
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
        self.control = threading.Thread(target=self._control, name=f"{node.get_name()}-control", daemon=True)
        if paced:
            self.control.start()

    def destroy(self) -> None:
        self.halt.set()
        if self.control.is_alive():
            self.control.join(timeout=5.0)
        self.action_server.destroy()
        destroyers: dict[str, Any] = {"Subscription": self.node.destroy_subscription, "Service": self.node.destroy_service,
                                      "Timer": self.node.destroy_timer}
        for handle in self.handles:
            destroyers[type(handle).__name__](handle)
        self.node.destroy_publisher(self.joint_pub)
        self.node.destroy_publisher(self.diagnostics_pub)
        if self.clock_pub is not None:
            self.node.destroy_publisher(self.clock_pub)

    @property
    def stopped(self) -> bool:
        return self.loop.stopped

    def now(self) -> float:
        return self.node.get_clock().now().nanoseconds * 1e-9

    def on_trajectory(self, data: bytes) -> None:
        """A serialized JointTrajectory, read before taking the lock (the control loop waits for the
        lock every tick, and a whole song's points take a few hundred ms to read)."""
        try:
            with collection_paused():
                trajectory = trajectory_from_msg(deserialize_message(data, JointTrajectory))
        except TrajectoryRejected as error:
            self.node.get_logger().error(f"trajectory rejected, holding the pose: {error}")
            return
        with self.lock:
            if self.stopped:
                self.node.get_logger().error("trajectory refused: commanding is stopped after a fault")
                return
            try:
                active = self.executor.submit(trajectory, self.now())
            except TrajectoryRejected as error:
                self.node.get_logger().error(f"trajectory rejected, holding the pose: {error}")
                return
        self.node.get_logger().info(f"trajectory of {active.duration:.1f} s starts in {active.start_time - self.now():.2f} s")

    def accept_goal(self, handle: ServerGoalHandle) -> None:
        # read under the lock, unlike on_trajectory: goals replace each other in the order they
        # take it, and two goals read in parallel could take it in either order
        with self.lock:
            try:
                if self.stopped:
                    raise TrajectoryRejected("commanding is stopped after a fault")
                goal = Goal.submitted(self.loop, trajectory_from_msg(handle.request.trajectory), self.now())
                self.goals.append(goal)
                submission: Goal | str = goal
            except TrajectoryRejected as error:
                submission = f"trajectory rejected, holding the pose: {error}"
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
                with self.lock:
                    now = self.now()
                    if handle.is_cancel_requested:
                        self.executor.stop()
                        verdict: tuple[Outcome, str] | None = (Outcome.PREEMPTED, "canceled: braking and holding the pose")
                    else:
                        verdict = goal.outcome(self.loop, now)
                    tracking = self.executor.tracking
                if verdict is not None:
                    break
                handle.publish_feedback(ExecuteTrajectory.Feedback(
                    progress=goal.progress(now), time_from_start=max(0.0, now - goal.trajectory.start_time),
                    tracking_error_rms=tracking.last_rms, tracking_error_max=tracking.last_max))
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
        with self.lock:
            return self._torque(request, response)

    def _torque(self, request: SetBool.Request, response: SetBool.Response) -> SetBool.Response:
        try:
            if request.data:
                self.executor.reset(self.backend.read_states().position)
                self.backend.set_torque(True)
                response.message = "torque on"
            else:
                self.loop.torque_off_at_rest(self.robot, self.now())
                response.message = "moving to the rest pose; torque goes off there"
            response.success = True
        except BackendError as error:
            response.success, response.message = False, str(error)
        return response

    def on_stop(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        with self.lock:
            self.executor.stop()
        response.success, response.message = True, "braking and holding the current pose"
        return response

    def _control(self) -> None:
        run_every(self.executor.dt, self.tick, self.halt, lambda error: self.node.get_logger().error(
            f"control tick failed: {type(error).__name__}: {error}", throttle_duration_sec=1.0))

    def tick(self) -> None:
        instants = self.loop.periods_due(self.now())
        if len(instants) >= LATE_PERIODS:
            self.node.get_logger().warning(f"control tick late: {len(instants)} periods of physics made up",
                                           throttle_duration_sec=1.0)
        state, faults = None, []
        with self.lock:
            for instant in instants:
                read, new_faults = self.loop.tick(float(instant))
                faults += new_faults
                for goal in self.goals:
                    goal.observe(self.loop)
                if read is None:
                    break
                state = read
                self.backend.step(self.executor.dt)  # a simulator's physics; nothing on hardware
        for fault in faults:
            self.node.get_logger().error(fault.message)
        if state is None:
            return
        if self.clock_pub is not None:
            self.clock_pub.publish(Clock(clock=Time(seconds=self.backend.now()).to_msg()))
        msg = JointState(name=list(self.robot.joints.names), position=state.position.tolist(),
                         velocity=state.velocity.tolist(), effort=state.effort.tolist())
        msg.header.stamp = self.node.get_clock().now().to_msg()
        self.joint_pub.publish(msg)

    def try_recover(self) -> None:
        with self.lock:
            recovered = self.loop.try_recover()
        if recovered:
            self.node.get_logger().warning("the bus is back: holding the current pose")

    def _robot_level(self) -> bytes:
        """ERROR while a fault stops commanding; WARN once faults were seen; else OK."""
        if self.stopped:
            return DiagnosticStatus.ERROR
        return DiagnosticStatus.WARN if self.loop.messages else DiagnosticStatus.OK

    def publish_diagnostics(self) -> None:
        with self.lock:
            array = self._diagnostics()
        self.diagnostics_pub.publish(array)

    def _diagnostics(self) -> DiagnosticArray:
        array = DiagnosticArray()
        array.header.stamp = self.node.get_clock().now().to_msg()
        name = self.node.get_name()
        for servo in self.backend.health():
            level = DiagnosticStatus.ERROR if servo.error_bits else DiagnosticStatus.OK
            array.status.append(DiagnosticStatus(
                level=level, name=f"{name}: {servo.joint}", hardware_id=servo.joint,
                message="error bits set" if servo.error_bits else "ok",
                values=[KeyValue(key="temperature", value=f"{servo.temperature:.1f}"),
                        KeyValue(key="voltage", value=f"{servo.voltage:.1f}"),
                        KeyValue(key="error_bits", value=str(servo.error_bits)),
                        KeyValue(key="communication_errors", value=str(servo.communication_errors))]))
        tracking = self.executor.tracking
        array.status.append(DiagnosticStatus(
            level=self._robot_level(), name=f"{name}: robot",
            message="; ".join(self.loop.messages[-3:]) or "ok",
            values=[KeyValue(key="tracking_error_rms", value=f"{tracking.last_rms:.4f}"),
                    KeyValue(key="safety_interventions", value=str(self.executor.safety.stats.interventions)),
                    KeyValue(key="control_stalls", value=str(self.executor.state.watchdog_trips)),
                    KeyValue(key="commanding", value="stopped" if self.stopped else "on")]))
        return array


LATE_PERIODS = 5  # a simulator's tick that makes up this many periods is logged (fewer: a timer's jitter)
THREADS = 8  # a driver node's executor threads: goals hold a thread each while they run; the timers need theirs

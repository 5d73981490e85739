"""The ROS interface shared by mujoco_sim and dynamixel_driver: one node class over any Backend.

Subscribes dance_controller/joint_trajectory (header stamp = start time), runs the executor at
``control_rate`` Hz, publishes /joint_states and /diagnostics, and serves
dance_controller/set_torque (std_srvs/SetBool) and dance_controller/stop (std_srvs/Trigger).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.time import Time
from sensor_msgs.msg import JointState
from std_srvs.srv import SetBool, Trigger
from trajectory_msgs.msg import JointTrajectory

from dance_description import RobotDescription, load_robot
from servo_driver.backend import Backend, BackendError
from servo_driver.executor import TrajectoryExecutor
from servo_driver.trajectory import Trajectory, TrajectoryRejected

LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)


def trajectory_from_msg(msg: JointTrajectory) -> Trajectory:
    times = np.array([p.time_from_start.sec + p.time_from_start.nanosec * 1e-9 for p in msg.points])
    positions = np.array([list(p.positions) for p in msg.points], dtype=float).reshape(len(msg.points), -1)
    has_velocity = bool(msg.points) and all(len(p.velocities) == len(msg.joint_names) for p in msg.points)
    velocities = np.array([list(p.velocities) for p in msg.points], dtype=float) if has_velocity else None
    return Trajectory(tuple(msg.joint_names), times, positions, velocities, Time.from_msg(msg.header.stamp).nanoseconds * 1e-9)


class DriverNode(Node):
    def __init__(self, name: str, make_backend: Callable[[RobotDescription], Backend]) -> None:
        super().__init__(name)
        self.declare_parameter("robot", "humanoid20", ParameterDescriptor(description="robot description name or folder"))
        self.declare_parameter("control_rate", 100.0, ParameterDescriptor(
            description="executor rate in Hz", floating_point_range=[FloatingPointRange(from_value=10.0, to_value=1000.0, step=0.0)]))
        self.robot = load_robot(self.get_parameter("robot").value)
        rate = float(self.get_parameter("control_rate").value)
        self.backend = make_backend(self.robot)
        self.backend.connect()
        self.backend.configure()
        self.backend.set_torque(True)
        state = self.backend.read_states()
        self.executor_core = TrajectoryExecutor(self.robot.joints, rate, initial=state.position)
        self.joint_pub = self.create_publisher(JointState, "/joint_states", 10)
        self.diagnostics_pub = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.create_subscription(JointTrajectory, "dance_controller/joint_trajectory", self.on_trajectory, LATCHED)
        self.create_service(SetBool, "dance_controller/set_torque", self.on_torque)
        self.create_service(Trigger, "dance_controller/stop", self.on_stop)
        self.faults: list[str] = []
        self.create_timer(1.0 / rate, self.tick)
        self.create_timer(1.0, self.publish_diagnostics)

    def now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def on_trajectory(self, msg: JointTrajectory) -> None:
        try:
            active = self.executor_core.submit(trajectory_from_msg(msg), self.now())
        except TrajectoryRejected as error:
            self.get_logger().error(f"trajectory rejected, holding the pose: {error}")
            return
        self.get_logger().info(f"trajectory of {active.duration:.1f} s starts in {active.start_time - self.now():.2f} s")

    def on_torque(self, request: SetBool.Request, response: SetBool.Response) -> SetBool.Response:
        self.executor_core.stop()
        self.backend.set_torque(bool(request.data))
        response.success, response.message = True, f"torque {'on' if request.data else 'off'}"
        return response

    def on_stop(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        self.executor_core.stop()
        response.success, response.message = True, "holding the current pose"
        return response

    def tick(self) -> None:
        try:
            state = self.backend.read_states()
            goal = self.executor_core.step(self.now(), state.position)
            self.backend.write_goals(goal)
            self.backend.wait_until(self.backend.now() + self.executor_core.dt)
        except BackendError as error:
            self.executor_core.stop()
            self.faults.append(str(error))
            self.get_logger().error(str(error))
            return
        for fault in self.backend.faults():
            self.faults.append(fault.message)
            self.get_logger().error(fault.message)
            if fault.fatal:
                self.executor_core.stop()
        msg = JointState(name=list(self.robot.joints.names), position=state.position.tolist(),
                         velocity=state.velocity.tolist(), effort=state.effort.tolist())
        msg.header.stamp = self.get_clock().now().to_msg()
        self.joint_pub.publish(msg)

    def publish_diagnostics(self) -> None:
        array = DiagnosticArray()
        array.header.stamp = self.get_clock().now().to_msg()
        for servo in self.backend.status():
            level = DiagnosticStatus.ERROR if servo.error_bits else DiagnosticStatus.OK
            array.status.append(DiagnosticStatus(
                level=level, name=f"{self.get_name()}: {servo.joint}", hardware_id=servo.joint,
                message="error bits set" if servo.error_bits else "ok",
                values=[KeyValue(key="temperature", value=f"{servo.temperature:.1f}"),
                        KeyValue(key="voltage", value=f"{servo.voltage:.1f}"),
                        KeyValue(key="error_bits", value=str(servo.error_bits)),
                        KeyValue(key="communication_errors", value=str(servo.communication_errors))]))
        tracking = self.executor_core.tracking
        array.status.append(DiagnosticStatus(
            level=DiagnosticStatus.ERROR if self.faults else DiagnosticStatus.OK, name=f"{self.get_name()}: robot",
            message="; ".join(self.faults[-3:]) or "ok",
            values=[KeyValue(key="tracking_error_rms", value=f"{tracking.last_rms:.4f}"),
                    KeyValue(key="safety_interventions", value=str(self.executor_core.safety.stats.interventions)),
                    KeyValue(key="control_stalls", value=str(self.executor_core.state.watchdog_trips))]))
        self.diagnostics_pub.publish(array)


def spin(node: Node) -> None:
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()

"""Node mujoco_sim: the MuJoCo twin with the same ROS interface as dynamixel_driver."""

from __future__ import annotations

import rclpy
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor
from rclpy.node import Node

from dance_description import load_robot
from servo_driver.backend import BackendError
from servo_driver.driver_node import DriverInterface, spin
from servo_driver.mujoco_backend import MujocoBackend


class MujocoSimNode(Node):
    def __init__(self) -> None:
        super().__init__("mujoco_sim")
        self.declare_parameter("robot", "humanoid20", ParameterDescriptor(description="robot description name or folder"))
        self.declare_parameter("control_rate", 100.0, ParameterDescriptor(
            description="executor rate in Hz", floating_point_range=[FloatingPointRange(from_value=10.0, to_value=1000.0, step=0.0)]))
        self.declare_parameter("publish_clock", False, ParameterDescriptor(
            description="publish the simulated time on /clock (for nodes run with use_sim_time:=true)"))
        self.declare_parameter("viewer", False, ParameterDescriptor(description="open MuJoCo's interactive viewer (needs a display)"))
        robot = load_robot(self.get_parameter("robot").value)
        # the control timer paces the loop, so physics steps as fast as it can inside each tick
        backend = MujocoBackend(robot=robot, realtime=False, viewer=bool(self.get_parameter("viewer").value))
        try:
            backend.connect()
        except BackendError as error:
            raise SystemExit(f"mujoco_sim: {error}") from None
        backend.set_torque(True)
        self.interface = DriverInterface(self, backend, robot, float(self.get_parameter("control_rate").value),
                                         publish_clock=bool(self.get_parameter("publish_clock").value))


def main(args: list[str] | None = None) -> None:
    rclpy.init(args=args)
    spin(MujocoSimNode())

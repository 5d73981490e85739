"""Node mujoco_sim: the MuJoCo twin with the same ROS interface as dynamixel_driver; its physics
and control loop run in a process of their own (control_process.py)."""

from __future__ import annotations

import functools

from rclpy.node import Node

from dance_description import load_robot
from dance_nodes.parameters import MUJOCO_SIM
from dance_nodes.schema import ParameterError, declare
from dance_nodes.spin import run
from servo_driver.control_process import ControlProcess, mujoco_backend
from servo_driver.driver_node import THREADS, DriverInterface
from servo_driver.errors import BackendError


class MujocoSimNode(Node):
    def __init__(self) -> None:
        super().__init__("mujoco_sim")
        try:
            params = declare(self, MUJOCO_SIM)
        except ParameterError as error:
            raise SystemExit(str(error)) from None
        robot = str(params["robot"])
        try:
            description = load_robot(robot)
            self.control = ControlProcess.start(functools.partial(mujoco_backend, robot, bool(params["viewer"])),
                                                robot, float(params["control_rate"]))
            self.control.activate()
        except (BackendError, ValueError) as error:
            raise SystemExit(f"mujoco_sim: {error}") from None
        self.interface = DriverInterface(self, self.control, self.control.reports, description,
                                         publish_clock=bool(params["publish_clock"]))

    def destroy_node(self) -> None:
        self.interface.destroy()  # its publishing stops before the publishers it uses go
        self.control.close()
        super().destroy_node()


def main(args: list[str] | None = None) -> None:
    run(MujocoSimNode, args, threads=THREADS)

"""Node mujoco_sim: the MuJoCo twin with the same ROS interface as dynamixel_driver."""

from __future__ import annotations

from rclpy.node import Node

from dance_description import load_robot
from dance_nodes.parameters import MUJOCO_SIM
from dance_nodes.schema import ParameterError, declare
from dance_nodes.spin import run
from servo_driver.driver_node import THREADS, DriverInterface
from servo_driver.errors import BackendError
from servo_driver.mujoco_backend import MujocoBackend


class MujocoSimNode(Node):
    def __init__(self) -> None:
        super().__init__("mujoco_sim")
        try:
            params = declare(self, MUJOCO_SIM)
        except ParameterError as error:
            raise SystemExit(str(error)) from None
        robot = load_robot(str(params["robot"]))
        # the control loop paces itself, so physics steps as fast as it can inside each tick
        backend = MujocoBackend(robot=robot, realtime=False, viewer=bool(params["viewer"]))
        try:
            backend.connect()
        except BackendError as error:
            raise SystemExit(f"mujoco_sim: {error}") from None
        backend.set_torque(True)
        self.interface = DriverInterface(self, backend, robot, float(params["control_rate"]),
                                         publish_clock=bool(params["publish_clock"]))

    def destroy_node(self) -> None:
        self.interface.destroy()  # its control loop stops before the publishers it uses go
        super().destroy_node()


def main(args: list[str] | None = None) -> None:
    run(MujocoSimNode, args, threads=THREADS)

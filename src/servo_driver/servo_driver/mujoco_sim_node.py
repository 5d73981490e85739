"""Node mujoco_sim: the MuJoCo twin with the same ROS interface as dynamixel_driver."""

from __future__ import annotations

import rclpy

from servo_driver.driver_node import DriverNode, spin
from servo_driver.mujoco_backend import MujocoBackend


def main(args: list[str] | None = None) -> None:
    rclpy.init(args=args)
    # the node's timer paces the loop, so physics steps as fast as it can inside each tick
    spin(DriverNode("mujoco_sim", lambda robot: MujocoBackend(robot=robot, realtime=False)))

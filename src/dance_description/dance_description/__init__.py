"""The humanoid: MJCF model, URDF, and the joint table every other package reads limits from."""

from dance_description.errors import RobotError
from dance_description.robot import JointTable, RobotDescription, load_robot, robot_names

__all__ = ["JointTable", "RobotDescription", "RobotError", "load_robot", "robot_names"]

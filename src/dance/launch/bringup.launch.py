"""ros2 launch dance bringup.launch.py [sim:=true] [music:=SONG] [port:=/dev/ttyUSB0] ...

Starts the nodes of dance.graph (the same list the workspace test fixture starts), each with
its parameter file from config/ and the launch arguments it reads. sim:=true (the default)
starts mujoco_sim, sim:=false dynamixel_driver; nothing else changes.
"""

import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition, UnlessCondition
from launch.substitutions import LaunchConfiguration, PythonExpression
from launch_ros.actions import Node

from dance.graph import GRAPH, LAUNCH_ARGUMENTS


def generate_launch_description() -> LaunchDescription:
    share = get_package_share_directory("dance")
    default_song = os.path.join(share, "songs", "default.ogg")
    actions = []
    for name, (default, description) in LAUNCH_ARGUMENTS.items():
        actions.append(DeclareLaunchArgument(name, default_value=default_song if name == "music" and not default else default,
                                             description=description))
    sim = LaunchConfiguration("sim")
    for spec in GRAPH:
        condition = None
        if spec.only == "sim":
            condition = IfCondition(sim)
        elif spec.only == "hardware":
            condition = UnlessCondition(sim)
        overrides = {parameter: LaunchConfiguration(argument) for parameter, argument in spec.arguments.items()}
        if "n_clusters" in overrides:
            overrides["n_clusters"] = PythonExpression(["int(", LaunchConfiguration("n_clusters"), ")"])
        actions.append(Node(
            package=spec.package,
            executable=spec.executable,
            name=spec.name,
            parameters=[os.path.join(share, "config", spec.config), overrides],
            output="screen",
            condition=condition,
        ))
    return LaunchDescription(actions)

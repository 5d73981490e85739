"""ros2 launch dance bringup.launch.py [sim:=true] [music:=SONG] [live:=true input:=DEVICE] [config:=robotis_op3] ...

Starts the nodes of dance.graph (the same list the workspace test fixture starts), each with
its parameter file from config/ and the overrides of the launch arguments given. sim:=true (the
default) starts mujoco_sim, sim:=false dynamixel_driver. live:=true dances to what the sound
input hears (music_listener and online_planner instead of music_analyzer, music_player and
dance_planner). An argument left empty passes nothing, so the parameter files (a driver
config's port and baud rate) apply.
"""

import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, OpaqueFunction
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

from dance.graph import LAUNCH_ARGUMENTS, started


def _nodes(context, share):  # noqa: ANN001, ANN202 - launch's OpaqueFunction signature
    arguments = {name: LaunchConfiguration(name).perform(context) for name in LAUNCH_ARGUMENTS}
    arguments["music"] = arguments["music"] or os.path.join(share, "songs", "default.ogg")
    return [Node(package=spec.package, executable=spec.executable, name=spec.name,
                 parameters=[os.path.join(share, "config", spec.config), overrides], output="screen")
            for spec, overrides in started(arguments)]


def generate_launch_description() -> LaunchDescription:
    share = get_package_share_directory("dance")
    actions = [DeclareLaunchArgument(name, default_value=default, description=description)
               for name, (default, description) in LAUNCH_ARGUMENTS.items()]
    actions.append(OpaqueFunction(function=_nodes, args=[share]))
    return LaunchDescription(actions)

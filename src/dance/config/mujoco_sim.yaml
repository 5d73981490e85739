# mujoco_sim's parameters: their types, defaults and ranges are its schema (dance_nodes/parameters.py;
# ros2 param describe /mujoco_sim <name> on a running graph). Set here only what you change.
mujoco_sim:
  ros__parameters: {}

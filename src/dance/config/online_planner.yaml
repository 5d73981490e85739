# online_planner's parameters: their types, defaults and ranges are its schema (dance_nodes/parameters.py;
# ros2 param describe /online_planner <name> on a running graph). Set here only what you change.
online_planner:
  ros__parameters: {}

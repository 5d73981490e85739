# dynamixel_driver's parameters: their types, defaults and ranges are its schema (dance_nodes/parameters.py;
# ros2 param describe /dynamixel_driver <name> on a running graph). Set here only what you change.
dynamixel_driver:
  ros__parameters: {}

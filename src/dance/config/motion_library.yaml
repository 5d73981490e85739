# motion_library's parameters: their types, defaults and ranges are its schema (dance_nodes/parameters.py;
# ros2 param describe /motion_library <name> on a running graph). Set here only what you change.
motion_library:
  ros__parameters: {}

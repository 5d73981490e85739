# music_analyzer's parameters: their types, defaults and ranges are its schema (dance_nodes/parameters.py;
# ros2 param describe /music_analyzer <name> on a running graph). Set here only what you change.
music_analyzer:
  ros__parameters: {}

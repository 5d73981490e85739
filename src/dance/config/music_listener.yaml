# music_listener's parameters: their types, defaults and ranges are its schema (dance_nodes/parameters.py;
# ros2 param describe /music_listener <name> on a running graph). Set here only what you change.
music_listener:
  ros__parameters: {}

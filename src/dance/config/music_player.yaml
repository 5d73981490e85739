# music_player's parameters: their types, defaults and ranges are its schema (dance_nodes/parameters.py;
# ros2 param describe /music_player <name> on a running graph). Set here only what you change.
music_player:
  ros__parameters:
    latency_offset: -0.0345     # s; written by dance calibrate

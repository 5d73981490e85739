music_player:
  ros__parameters:
    latency_offset: -0.0309     # s; written by dance calibrate
    audio_output: "null"    # keeps time without sound

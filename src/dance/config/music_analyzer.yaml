music_analyzer:
  ros__parameters:
    audio_file: ""          # set by the launch argument music (the bundled song when empty)
    n_clusters: 0           # 0: automatic (best silhouette)
    beats_per_segment: 16

# One segment of a song: beats_per_segment beats (16 by default), starting on a bar line.
uint32 index
float64 start          # s from the first audio sample
float64 end            # s
float64[] beats        # s, the segment's beat times
string label           # the cluster's letter, "A" for the first segment's cluster
uint32 cluster         # cluster index, row of MusicAnalysis.centroids
float64[] features     # in the order of MusicAnalysis.feature_names (30 GTZAN features)
float64 intensity      # music intensity in [0, 1] over the song

# The analysis of one song; published once, latched (reliable, transient local).
std_msgs/Header header
string audio               # path of the analysed file
float64 duration           # s
float64 tempo_bpm
float64[] beats            # s
float64[] downbeats        # s, bar starts
uint32 beats_per_bar
string labels              # one letter per segment, e.g. "ABACAB"
uint32 n_clusters
string[] feature_names     # 30 names, fixed order
float64[] centroids        # n_clusters x len(feature_names), row-major, standardised space
MusicSegment[] segments

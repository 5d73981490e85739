# Published by music_listener at each bar line: the bar just heard, summarised as the offline
# segments are.
std_msgs/Header header            # stamp: the bar's first beat
builtin_interfaces/Time end       # the next bar line
uint8 beats
float64 tempo_bpm
float64[] features                # 30, in the order of MusicAnalysis.feature_names
float64 loudness_db               # mean RMS level
float64 onsets_per_second

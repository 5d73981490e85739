# Published by music_listener: the next beat, before it sounds. A prediction that moves is
# published again with the same index.
std_msgs/Header header            # stamp: when the beat will sound (the clock the driver uses)
uint32 index                      # beats since the input started
uint8 bar_position                # 0: a bar line
uint8 beats_per_bar
float64 tempo_bpm
float64 confidence                # 0..1: the tempo model's probability of the beat at that time, to 20 ms
bool has_beat                     # false: no steady beat (silence, speech, applause, or not locked yet)
builtin_interfaces/Time issued    # when the prediction was made (the lead is stamp - issued)

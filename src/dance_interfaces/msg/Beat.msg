# Published by music_player when a beat sounds.
std_msgs/Header header     # stamp: the time the beat sounds
uint32 index               # beat index in the song
bool downbeat              # true on a bar start
int32 segment_index        # -1 outside every segment
string label               # the segment's label, "" outside every segment
float64 song_time          # s from the first audio sample

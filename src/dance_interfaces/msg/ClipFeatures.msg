# Metadata and motion features of one clip of the motion library.
string name
uint32 n_beats
float64 native_tempo_bpm   # the tempo the clip was made for
string[] tags
bool mirrorable
float64 intensity          # m: sum over joints and frames of |x_i(j+1) - x_i(j)|, sampled as the motion_library README says
float64 span               # m: sum over joints and frames of |x_i(j) - c_i|
float64 density            # intensity / span

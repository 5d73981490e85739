# One music segment and the clip the planner chose for it.
uint32 index
string label
float64 start              # s from the first audio sample
float64 end                # s
string clip                # clip name
bool mirrored
float64 warp               # |segment tempo / clip native tempo - 1| after half/double time
string[] criteria          # criterion names, same order as scores
float64[] scores           # this segment's share of each criterion, in [0, 1]

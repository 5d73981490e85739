# A planned dance. header.stamp is the start time: the first audio sample sounds and the
# trajectory's time_from_start = 0 is reached at this instant.
std_msgs/Header header
string audio
string solver
float64 score              # E = sum_i k_i E_Ci under the run's weights
string[] criteria          # criterion names, same order as weights and criteria_scores
float64[] weights
float64[] criteria_scores
PlannedSegment[] segments
string[] notes             # what synthesis had to change (slowed or shrunk moves), if anything

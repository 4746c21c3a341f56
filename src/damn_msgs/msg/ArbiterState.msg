# The result of one arbitration cycle of an arbiter (published every cycle): a 1-D arbiter's,
# or a coupled arbiter's on a grid of several axes (then combined, smoothed, vetoed and each
# behavior's votes are row-major over `axes`, the last axis fastest).
std_msgs/Header header   # stamp = time of the cycle
string space             # command space name, e.g. "turn" or "speed"
string mode              # arbitration mode: "damn", "priority" or "average"
string weight_set        # name of the weight set in force (mode_manager's mode), "" if none
float32 min              # command value of option 0 (a coupled arbiter: of its first axis)
float32 max              # command value of the last option (a coupled arbiter: of its first axis)
float64 smoothing_sigma  # Gaussian sigma in force, space units (so a bag can be re-arbitrated)
float64 vote_timeout     # s, default vote lifetime in force
float32[] combined       # normalized weighted sum of the fresh votes
float32[] smoothed       # combined after Gaussian smoothing (== combined if smoothing is off)
int32 peak_index         # best option in smoothed (-1 if not valid)
float64 command          # interpolated command in space units; fallback value if not valid (coupled: the first axis')
bool valid               # false: no fresh votes, every option vetoed, or no safety behavior fresh
string reason            # why not valid ("" when valid)
uint8[] vetoed           # 1 for each option vetoed in this cycle
BehaviorState[] behaviors
time votes_stamp         # header stamp of the VoteArray whose arrival ran this cycle (cycle_on_vote); 0 for a timer cycle
string votes_behavior    # that VoteArray's behavior ("" for a timer cycle): with votes_stamp, traces a command to its input
VoteAxis[] axes          # a coupled arbiter's axes (its grid); empty for a 1-D arbiter (min, max, len(combined))
float64[] axis_sigmas    # a coupled arbiter's Gaussian sigma per axis, axis units; empty for a 1-D arbiter
float64[] commands       # a coupled arbiter's command, one value per axis (fallbacks if not valid); empty for 1-D

# One behavior's coupled votes on a grid of options of several command spaces at once
# (e.g. turn x speed: the paper's sec. 2.4 "a combination of turn and speed"), for a coupled
# arbiter (damn_arbiter/Arbiter with ~axes). Validated like VoteArray.
std_msgs/Header header   # stamp = when the votes were computed (used for freshness)
string behavior          # must match a behavior configured on the arbiter
VoteAxis[] axes          # the arbiter's axes, in its order and by name (e.g. turn, then speed)
float32[] votes          # prod(axes[].count) values in [-1, 1], row-major: the last axis fastest
duration lifetime        # how long these votes stay fresh; 0 = the arbiter's ~vote_timeout

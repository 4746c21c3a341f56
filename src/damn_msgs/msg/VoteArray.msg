# One behavior's votes on a 1-D command space (DAMN, Rosenblatt & Thorpe, sec. 2.1).
# votes[i] is the vote for the command value min + i*(max-min)/(len(votes)-1).
std_msgs/Header header   # stamp = when the votes were computed (used for freshness)
string behavior          # must match a behavior configured on the arbiter
float32 min              # command value of votes[0] (e.g. curvature in 1/m, speed in m/s)
float32 max              # command value of votes[-1]; must be > min
float32[] votes          # each in [-1, 1]; -1 = against, 0 = no opinion, +1 = for; at least 2
duration lifetime        # how long these votes stay fresh; 0 = the arbiter's ~vote_timeout

# A behavior's direct votes on pan x tilt options of the field-of-regard arbiter, on the
# behavior's own grid (resampled to the arbiter's: bilinear inside, 0 outside). Angles in
# rad: pan > 0 turns the cameras left (REP 103), tilt > 0 points them down.
std_msgs/Header header   # stamp = when computed (freshness)
string behavior          # must be configured on the arbiter
float32 pan_min          # pan of votes for pan index 0
float32 pan_max          # > pan_min
uint32 pan_count         # >= 2
float32 tilt_min
float32 tilt_max         # > tilt_min
uint32 tilt_count        # >= 2
float32[] votes          # pan_count * tilt_count values in [-1, 1], pan-major (tilt fastest)
duration lifetime        # how long they stay fresh; 0 = the arbiter's ~vote_timeout

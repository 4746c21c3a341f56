# Vehicle command produced by damn_arbiter/CommandMux from the turn and speed arbiters.
std_msgs/Header header
float64 curvature        # 1/m, positive = left turn (REP 103)
float64 speed            # m/s (0 whenever valid is false)
bool valid               # false: a stop forced by estop, invalid or stale arbiter state

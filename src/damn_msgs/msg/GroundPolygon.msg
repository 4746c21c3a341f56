# One field-of-regard ground vote: a polygon on the ground plane and how much a behavior
# wants (+1) or does not want (-1) the cameras to look there.
geometry_msgs/Polygon polygon  # >= 3 vertices in the GroundVotes header frame; z is ignored
float32 vote                   # [-1, 1]

# A road of the world (ground truth): a polyline centre line with a width.
string name
float64 width                    # m, full width
geometry_msgs/Point[] centerline # map frame, z = 0

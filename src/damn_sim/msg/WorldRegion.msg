# A named region of the world with a mode, for the mode manager's annotated maps.
string name
string mode
geometry_msgs/Point[] polygon    # map frame vertices, z = 0

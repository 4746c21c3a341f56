# The loaded world (ground truth), latched on damn_sim/world.
std_msgs/Header header           # frame_id = map frame
string name
string file
uint32 seed                      # seed in use for sensor noise
float64 size_x                   # m, world extent along x, centred on the map origin
float64 size_y                   # m
geometry_msgs/Pose2D start       # vehicle start pose (base_link)
geometry_msgs/Point[] waypoints  # in order; the last one is the goal (may be empty)
float64 goal_tolerance           # m
WorldObstacle[] obstacles
WorldRoad[] roads
WorldRegion[] regions

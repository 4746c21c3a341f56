# One obstacle of the world (ground truth).
string name
string type                  # "box" or "cylinder"
geometry_msgs/Pose pose      # centre of the solid in the map frame
geometry_msgs/Vector3 size   # m; box: x, y, z extents; cylinder: 2 radius, 2 radius, height

# The vehicle's chassis started touching something other than the ground (from Bullet contacts).
std_msgs/Header header       # stamp = sim time of the first contact, frame_id = map frame
string object                # name of what was hit (world file obstacle name, e.g. "box_3")
geometry_msgs/Point point    # contact point in the map frame
float64 speed                # m/s, vehicle speed at the contact
uint32 count                 # collisions so far in this run, including this one

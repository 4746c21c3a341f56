# The result of one field-of-regard arbitration cycle (for rviz and bags). Arrays over the
# pan x tilt options are pan-major (tilt fastest): option k has pan index k / tilt_count.
std_msgs/Header header           # stamp = time of the cycle; frame_id = the odom frame of the map
string base_frame                # vehicle frame of the footprints
float32 pan_min                  # rad
float32 pan_max
uint32 pan_count
float32 tilt_min                 # rad, > 0 down
float32 tilt_max
uint32 tilt_count
float64 smoothing_sigma_pan      # rad
float64 smoothing_sigma_tilt     # rad
float32[] combined               # normalized weighted sum of the behaviors' option votes
float32[] smoothed               # after 2-D Gaussian smoothing
uint8[] vetoed                   # 1 = option vetoed
int32 peak_index                 # best option of smoothed, -1 if not valid
float64 pan                      # rad, the command (interpolated; fallback if not valid)
float64 tilt                     # rad
bool valid
string reason                    # why not valid ("" when valid)
geometry_msgs/Pose2D vehicle     # the vehicle's pose in header.frame_id used this cycle
geometry_msgs/Point32[] footprints     # 4 vertices per option (base_frame, z = 0), in option order
geometry_msgs/Polygon chosen_footprint # footprint of (pan, tilt) in header.frame_id
BehaviorState[] behaviors        # votes = accepted ground + direct messages; age since the newest

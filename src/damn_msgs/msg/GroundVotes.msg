# One behavior's ground votes for the field-of-regard arbiter (paper, sec. 2.1, Figure 3).
# The arbiter transforms them into its odom-frame vote map (tf at header.stamp) and keeps
# them as the vehicle moves; each vote decays as exp(-age / ~vote_decay) and is forgotten
# after ~max_vote_age. Every map cell whose centre is inside a polygon (or patch cell) gets
# its vote; later polygons and messages overwrite earlier ones cell by cell.
std_msgs/Header header        # frame_id: frame of the points ("" = the arbiter's ~odom_frame); stamp: when voted
string behavior               # must be configured on the arbiter
bool clear                    # true: forget this behavior's earlier ground votes first
GroundPolygon[] polygons
# Optional cell patch in header.frame_id: cell (i, j) is the square of side patch_resolution
# centred on patch_origin + (i, j) * patch_resolution; patch_votes row-major, i fastest,
# NaN = no vote. patch_width = 0 means no patch.
float32 patch_resolution      # m, > 0 if there is a patch
geometry_msgs/Point patch_origin
uint32 patch_width
uint32 patch_height
float32[] patch_votes

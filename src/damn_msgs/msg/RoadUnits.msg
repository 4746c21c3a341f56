# Output layer of an ALVINN-like road follower (paper, sec. 2.2 and Figure 5): activations
# of `units` output units, each for a steering curvature evenly spaced from min to max.
std_msgs/Header header   # stamp = time of the image the units were computed from
float32 min              # curvature (1/m) of units[0]
float32 max              # curvature (1/m) of units[-1]
float32[] units          # activations in [-1, 1]; the hump marks the steering that follows the road
bool valid               # false: no road seen (occluded, off the road): ignore the units

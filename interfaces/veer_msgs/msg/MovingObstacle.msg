# One moving obstacle: a disc, tracked from the laser (moving at constant velocity) or known
# to its source (the simulator's ground truth, with its future path).

# The track's id, stable while the track lives.
uint32 id

# Centre [m] and velocity [m/s] in the header's frame of the array.
geometry_msgs/Point position
geometry_msgs/Vector3 velocity

# Radius of the disc that holds the obstacle's points [m].
float64 radius

# Updates the track has had.
uint32 hits

# Its centre's future, when the source knows it (the simulator's ground truth): path[k] is
# the centre (k + 1) * path_dt seconds after the header's time, in the header's frame. Empty
# (and path_dt 0) for a tracked obstacle, which is predicted from its velocity.
float64 path_dt
geometry_msgs/Point[] path

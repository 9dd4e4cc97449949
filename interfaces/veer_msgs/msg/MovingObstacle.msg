# One moving obstacle tracked from the laser: a disc moving at constant velocity.

# The track's id, stable while the track lives.
uint32 id

# Centre [m] and velocity [m/s] in the header's frame of the array.
geometry_msgs/Point position
geometry_msgs/Vector3 velocity

# Radius of the disc that holds the obstacle's points [m].
float64 radius

# Updates the track has had.
uint32 hits

# The moving obstacles the DWA controller tracks, at the header's time and in its frame.
std_msgs/Header header
MovingObstacle[] obstacles

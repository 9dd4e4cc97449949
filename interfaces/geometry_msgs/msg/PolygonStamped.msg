# This represents a Polygon with reference coordinate frame and timestamp

std_msgs/Header header
Polygon polygon

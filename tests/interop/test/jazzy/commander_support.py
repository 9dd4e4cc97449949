"""What the nav2_simple_commander scripts here share."""
from geometry_msgs.msg import PoseStamped


def map_pose(navigator, x, y):
    """A PoseStamped at (x, y) in the map frame, facing +x, stamped now."""
    p = PoseStamped()
    p.header.frame_id = "map"
    p.header.stamp = navigator.get_clock().now().to_msg()
    p.pose.position.x = x
    p.pose.position.y = y
    p.pose.orientation.w = 1.0
    return p

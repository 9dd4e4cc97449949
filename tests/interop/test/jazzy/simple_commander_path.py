"""Asks Veer's planner for a path with Nav2 Jazzy's nav2_simple_commander (BasicNavigator.getPath,
the compute_path_to_pose action), from the robot to (X, Y), and for one to a goal off the map;
prints one JSON line.

  simple_commander_path.py X Y
"""
import json
import sys

import rclpy
from geometry_msgs.msg import PoseStamped
from commander_support import map_pose
from nav2_simple_commander.robot_navigator import BasicNavigator


def main():
    rclpy.init()
    navigator = BasicNavigator()
    x, y = float(sys.argv[1]), float(sys.argv[2])
    path = navigator.getPath(PoseStamped(), map_pose(navigator, x, y))
    off = navigator._getPathImpl(PoseStamped(), map_pose(navigator, 100.0, 100.0))
    print(json.dumps({
        "poses": len(path.poses) if path else 0,
        "frame": path.header.frame_id if path else None,
        "last": [path.poses[-1].pose.position.x, path.poses[-1].pose.position.y] if path else None,
        "off_status": navigator.status,
        "off_code": off.error_code if off else None}), flush=True)


if __name__ == "__main__":
    main()

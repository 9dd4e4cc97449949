"""Follows waypoints with Nav2 Jazzy's nav2_simple_commander, as Nav2's waypoint example does:
waitUntilNav2Active, followWaypoints, getFeedback (current_waypoint) until isTaskComplete,
getResult. Prints one JSON line; exit status 0 when the task SUCCEEDED.

  simple_commander_waypoints.py X1 Y1 X2 Y2 ...
"""
import json
import sys

import rclpy
from commander_support import map_pose
from nav2_simple_commander.robot_navigator import BasicNavigator, TaskResult


def main():
    rclpy.init()
    navigator = BasicNavigator()
    navigator.waitUntilNav2Active(navigator="navigator", localizer="robot_localization")
    coords = [float(v) for v in sys.argv[1:]]
    poses = [map_pose(navigator, x, y) for x, y in zip(coords[0::2], coords[1::2])]
    navigator.followWaypoints(poses)
    seen = []
    while not navigator.isTaskComplete():
        f = navigator.getFeedback()
        if f is not None and (not seen or seen[-1] != f.current_waypoint):
            seen.append(f.current_waypoint)
    result = navigator.getResult()
    missed = navigator.result_future.result().result.missed_waypoints
    print(json.dumps({"result": str(result), "waypoints": seen,
                      "missed": [m.index for m in missed]}), flush=True)
    sys.exit(0 if result == TaskResult.SUCCEEDED else 1)


if __name__ == "__main__":
    main()

"""Drives Veer with Nav2 Jazzy's nav2_simple_commander, as a Nav2 user's script would: goToPose,
then getFeedback until isTaskComplete, then getResult. Exit status 0 when the task SUCCEEDED.

  simple_commander_goto.py X Y

Veer has no lifecycle nodes: BasicNavigator.waitUntilNav2Active() would wait for
bt_navigator/get_state forever, so the script does not call it (docs/ros2.md).
"""
import json
import sys

import rclpy
from geometry_msgs.msg import PoseStamped
from nav2_simple_commander.robot_navigator import BasicNavigator, TaskResult


def main():
    rclpy.init()
    navigator = BasicNavigator()
    goal = PoseStamped()
    goal.header.frame_id = "map"
    goal.header.stamp = navigator.get_clock().now().to_msg()
    goal.pose.position.x = float(sys.argv[1])
    goal.pose.position.y = float(sys.argv[2])
    goal.pose.orientation.w = 1.0
    if not navigator.goToPose(goal):
        print(json.dumps({"accepted": False}), flush=True)
        sys.exit(1)
    feedback = 0
    least = None
    while not navigator.isTaskComplete():
        f = navigator.getFeedback()
        if f is not None:
            feedback += 1
            least = f.distance_remaining if least is None else min(least, f.distance_remaining)
    result = navigator.getResult()
    print(json.dumps({"accepted": True, "result": str(result), "feedback": feedback,
                      "least_distance_remaining": least}), flush=True)
    sys.exit(0 if result == TaskResult.SUCCEEDED else 1)


if __name__ == "__main__":
    main()

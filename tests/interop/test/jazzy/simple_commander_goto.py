"""Drives Veer with Nav2 Jazzy's nav2_simple_commander, as a Nav2 user's script would:
waitUntilNav2Active, goToPose, then getFeedback until isTaskComplete, then getResult. Exit
status 0 when the task SUCCEEDED.

  simple_commander_goto.py X Y

Veer's navigator is the managed node `navigator` (Nav2's is `bt_navigator`), and the simulated
stack localizes without AMCL: waitUntilNav2Active is told so (docs/ros2.md).
"""
import json
import sys

import rclpy
from geometry_msgs.msg import PoseStamped
from nav2_simple_commander.robot_navigator import BasicNavigator, TaskResult


def main():
    rclpy.init()
    navigator = BasicNavigator()
    navigator.waitUntilNav2Active(navigator="navigator", localizer="robot_localization")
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

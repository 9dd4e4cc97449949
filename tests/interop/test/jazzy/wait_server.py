"""An rclpy action server of nav2_msgs/action/Wait (node /py_waiter), run with the real ROS 2
Jazzy's Python: it feeds back the time left every 0.1 s and succeeds once the time has passed.

  wait_server.py ACTION
"""
import sys
import time

import rclpy
from builtin_interfaces.msg import Duration
from nav2_msgs.action import Wait
from rclpy.action import ActionServer, CancelResponse


def execute(goal_handle):
    asked = goal_handle.request.time.sec + goal_handle.request.time.nanosec * 1e-9
    start = time.monotonic()
    while time.monotonic() - start < asked:
        if goal_handle.is_cancel_requested:
            goal_handle.canceled()
            return Wait.Result()
        left = asked - (time.monotonic() - start)
        feedback = Wait.Feedback()
        feedback.time_left = Duration(sec=int(left), nanosec=int((left % 1) * 1e9))
        goal_handle.publish_feedback(feedback)
        time.sleep(0.1)
    goal_handle.succeed()
    result = Wait.Result()
    waited = time.monotonic() - start
    result.total_elapsed_time = Duration(sec=int(waited), nanosec=int((waited % 1) * 1e9))
    return result


def main():
    rclpy.init()
    node = rclpy.create_node("py_waiter")
    ActionServer(node, Wait, sys.argv[1], execute,
                 cancel_callback=lambda _: CancelResponse.ACCEPT)
    print("ready", flush=True)
    executor = rclpy.executors.MultiThreadedExecutor()
    executor.add_node(node)
    try:
        executor.spin()
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    main()

"""Drives Veer under Nav2's names (launch-scripts/nav2_compat.launch.yaml) with Nav2 Jazzy's
nav2_simple_commander and nothing but its defaults, as a Nav2 user's script does:
setInitialPose, waitUntilNav2Active() (amcl, the initial pose, bt_navigator), getPath,
getPathThroughPoses, clearAllCostmaps, followWaypoints, goThroughPoses, goToPose with
cancelTask, goToPose to the world's goal, spin and backup (BasicNavigator's defaults), a
`wait` goal from an rclpy ActionClient (Jazzy's BasicNavigator has no wait()), then
lifecycleShutdown. Prints one JSON line of what it saw; exit status 0 when the last goal
SUCCEEDED.

  nav2_compat_commander.py START_X START_Y GOAL_X GOAL_Y
"""
import json
import sys
import time

import rclpy
from action_msgs.msg import GoalStatus
from builtin_interfaces.msg import Duration
from commander_support import map_pose
from lifecycle_msgs.srv import GetState
from nav2_msgs.action import Wait
from nav2_simple_commander.robot_navigator import BasicNavigator, TaskResult
from rclpy.action import ActionClient
from std_srvs.srv import Trigger


def call(navigator, srv_type, name):
    client = navigator.create_client(srv_type, name)
    if not client.wait_for_service(timeout_sec=30.0):
        return None
    future = client.call_async(srv_type.Request())
    rclpy.spin_until_future_complete(navigator, future, timeout_sec=30.0)
    return future.result()


def wait_goal(navigator, seconds):
    """Sends behavior_server's wait a goal of `seconds`; returns its final status (a
    GoalStatus STATUS_* value, None when no answer came) and the feedback count."""
    client = ActionClient(navigator, Wait, "wait")
    if not client.wait_for_server(timeout_sec=30.0):
        return None, 0
    feedback = []
    goal = Wait.Goal()
    goal.time = Duration(sec=seconds)
    sent = client.send_goal_async(goal, feedback_callback=feedback.append)
    rclpy.spin_until_future_complete(navigator, sent, timeout_sec=30.0)
    handle = sent.result()
    if handle is None or not handle.accepted:
        return None, len(feedback)
    result = handle.get_result_async()
    rclpy.spin_until_future_complete(navigator, result, timeout_sec=seconds + 30.0)
    return (result.result().status if result.result() else None), len(feedback)


def drive(navigator, until=None):
    """Spins until the task is complete (or until(feedback) says to cancel); returns the
    result and the feedback count."""
    feedback = 0
    canceled = False
    while not navigator.isTaskComplete():
        f = navigator.getFeedback()
        if f is not None:
            feedback += 1
            if until is not None and not canceled and until(f):
                navigator.cancelTask()
                canceled = True
    return str(navigator.getResult()), feedback


def main():
    sx, sy, gx, gy = (float(a) for a in sys.argv[1:5])
    rclpy.init()
    navigator = BasicNavigator()
    out = {}
    start = map_pose(navigator, sx, sy)
    navigator.setInitialPose(start)
    navigator.waitUntilNav2Active()
    out["active"] = True
    manager = call(navigator, Trigger, "lifecycle_manager_navigation/is_active")
    out["is_active"] = manager.success if manager else None

    path = navigator.getPath(start, map_pose(navigator, gx, gy))
    out["path_poses"] = len(path.poses) if path else 0
    through = navigator.getPathThroughPoses(
        start, [map_pose(navigator, sx + 1.0, sy), map_pose(navigator, gx, gy)])
    out["through_poses"] = len(through.poses) if through else 0
    out["through_last"] = ([through.poses[-1].pose.position.x, through.poses[-1].pose.position.y]
                           if through else None)
    navigator.clearAllCostmaps()
    out["cleared"] = True

    navigator.followWaypoints([map_pose(navigator, sx + 1.0, sy), map_pose(navigator, sx + 0.5, sy)])
    out["waypoints"], _ = drive(navigator)
    out["missed"] = [m.index for m in navigator.result_future.result().result.missed_waypoints]
    navigator.goThroughPoses([map_pose(navigator, sx + 1.0, sy),
                              map_pose(navigator, sx + 0.5, sy)])
    out["through"], out["through_feedback"] = drive(navigator)

    navigator.goToPose(map_pose(navigator, gx, gy))
    began = time.monotonic()
    out["canceled"], out["cancel_feedback"] = drive(
        navigator, until=lambda f: time.monotonic() - began > 3.0)

    navigator.goToPose(map_pose(navigator, gx, gy))
    out["result"], out["feedback"] = drive(navigator)

    out["spin_accepted"] = navigator.spin()
    out["spin"], out["spin_feedback"] = drive(navigator)
    out["backup_accepted"] = navigator.backup()
    out["backup"], out["backup_feedback"] = drive(navigator)
    status, out["wait_feedback"] = wait_goal(navigator, 1)
    out["wait"] = status == GoalStatus.STATUS_SUCCEEDED

    navigator.lifecycleShutdown()
    state = call(navigator, GetState, "bt_navigator/get_state")
    out["after_shutdown"] = state.current_state.label if state else None
    print(json.dumps(out), flush=True)
    sys.exit(0 if out["result"] == str(TaskResult.SUCCEEDED) else 1)


if __name__ == "__main__":
    main()

"""Deactivates Veer's DWA controller (a managed node) while it drives the robot, with the real
ROS 2 Jazzy's rclpy, and reports what followed as one JSON line: the transition's events (their
stamps are the controller's sim time), the commands on /cmd_vel from the deactivation on,
the robot's true speed (/sim/ground_truth) once it had time to brake, and the controller's state
after activating it again.

  controller_deactivate_probe.py GOAL_X GOAL_Y
"""
import json
import sys
import time

import rclpy
from geometry_msgs.msg import Twist
from lifecycle_msgs.msg import Transition, TransitionEvent
from lifecycle_msgs.srv import ChangeState, GetState
from nav2_msgs.action import NavigateToPose
from nav_msgs.msg import Odometry
from rclpy.action import ActionClient

TIMEOUT = 90.0


def main():
    gx, gy = float(sys.argv[1]), float(sys.argv[2])
    rclpy.init()
    node = rclpy.create_node("controller_deactivate_probe")
    state = {"cmds": [], "events": [], "truth_v": None, "phase": None}

    def on_cmd(m):
        # [v, w, phase]: "during" from the deactivate request to its answer, then "after".
        if state["phase"] is not None:
            state["cmds"].append([m.linear.x, m.angular.z, state["phase"]])

    def on_event(e):
        state["events"].append((e.start_state.label, e.goal_state.label, e.timestamp))

    def on_truth(m):
        state["truth_v"] = m.twist.twist.linear.x

    node.create_subscription(Twist, "/cmd_vel", on_cmd, 50)
    node.create_subscription(TransitionEvent, "/dwa_controller/transition_event", on_event, 50)
    node.create_subscription(Odometry, "/sim/ground_truth", on_truth, 10)
    change = node.create_client(ChangeState, "/dwa_controller/change_state")
    get = node.create_client(GetState, "/dwa_controller/get_state")
    nav = ActionClient(node, NavigateToPose, "/navigate_to_pose")
    out = {}

    def spin_until(done, timeout=TIMEOUT):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not done():
            rclpy.spin_once(node, timeout_sec=0.05)
        return done()

    def call(client, request):
        if not client.wait_for_service(timeout_sec=TIMEOUT):
            raise RuntimeError("no service " + client.srv_name)
        future = client.call_async(request)
        rclpy.spin_until_future_complete(node, future, timeout_sec=TIMEOUT)
        return future.result()

    if not nav.wait_for_server(timeout_sec=TIMEOUT):
        raise RuntimeError("no navigate_to_pose server")
    goal = NavigateToPose.Goal()
    goal.pose.header.frame_id = "map"
    goal.pose.pose.position.x = gx
    goal.pose.pose.position.y = gy
    goal.pose.pose.orientation.w = 1.0
    sent = nav.send_goal_async(goal)
    rclpy.spin_until_future_complete(node, sent, timeout_sec=TIMEOUT)
    handle = sent.result()
    out["moving"] = spin_until(lambda: (state["truth_v"] or 0.0) > 0.2)

    state["phase"] = "during"
    req = ChangeState.Request()
    req.transition.id = Transition.TRANSITION_DEACTIVATE
    out["deactivated"] = call(change, req).success
    state["phase"] = "after"
    # Long enough to brake from top speed (0.6 m/s at 0.3 m/s^2) and settle.
    spin_until(lambda: False, timeout=4.0)
    out["cmds"] = state["cmds"]
    out["events"] = state["events"]
    out["truth_v"] = state["truth_v"]
    out["state"] = call(get, GetState.Request()).current_state.label

    req.transition.id = Transition.TRANSITION_ACTIVATE
    out["reactivated"] = call(change, req).success
    cancel = handle.cancel_goal_async()
    rclpy.spin_until_future_complete(node, cancel, timeout_sec=TIMEOUT)
    print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main()

"""An rclpy client of Veer's /navigate_to_pose (nav2_msgs/action/NavigateToPose), run with the
real ROS 2 Jazzy's Python. Each step prints one JSON line; the tests read them.

  navigate_probe.py X Y STEP...   STEP: cancel_stops | preempt | bad_goals | cancel_unknown
"""
import json
import sys
import time
import uuid

import rclpy
from action_msgs.srv import CancelGoal
from nav2_msgs.action import NavigateToPose
from nav_msgs.msg import Odometry
from rclpy.action import ActionClient
from rclpy.executors import SingleThreadedExecutor

TIMEOUT = 90.0


def say(**kw):
    print(json.dumps(kw), flush=True)


class Probe:
    def __init__(self, x, y):
        self.goal_xy = (x, y)
        self.node = rclpy.create_node("navigate_probe")
        self.executor = SingleThreadedExecutor()
        self.executor.add_node(self.node)
        self.client = ActionClient(self.node, NavigateToPose, "/navigate_to_pose")
        self.cancel = self.node.create_client(CancelGoal, "/navigate_to_pose/_action/cancel_goal")
        self.odom = None
        self.node.create_subscription(Odometry, "/odom", self.on_odom, 10)
        if not self.client.wait_for_server(timeout_sec=TIMEOUT):
            say(step="wait_for_server", ok=False)
            sys.exit(2)
        self.feedback = []

    def on_odom(self, m):
        self.odom = m

    def speed(self):
        return abs(self.odom.twist.twist.linear.x) if self.odom else None

    def spin_until(self, future, timeout=TIMEOUT):
        self.executor.spin_until_future_complete(future, timeout_sec=timeout)
        if not future.done():
            raise RuntimeError("no answer within %s s" % timeout)
        return future.result()

    def spin_for(self, seconds, until=lambda: False):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline and not until():
            self.executor.spin_once(timeout_sec=0.05)

    def send(self, x, y, frame="map"):
        goal = NavigateToPose.Goal()
        goal.pose.header.frame_id = frame
        goal.pose.pose.position.x = x
        goal.pose.pose.position.y = y
        goal.pose.pose.orientation.w = 1.0
        self.feedback = []
        return self.spin_until(self.client.send_goal_async(
            goal, feedback_callback=lambda m: self.feedback.append(m.feedback)))

    def cancel_stops(self):
        handle = self.send(*self.goal_xy)
        # Driving: the distance remaining falls and the robot moves.
        self.spin_for(TIMEOUT, lambda: len(self.feedback) > 5 and self.speed() is not None and
                      self.speed() > 0.05)
        fb = self.feedback[-1] if self.feedback else None
        moving = self.speed()
        answer = self.spin_until(handle.cancel_goal_async())
        result = self.spin_until(handle.get_result_async())
        # The robot stops: its odometry's speed goes to zero.
        self.spin_for(20.0, lambda: self.speed() is not None and self.speed() < 0.01)
        say(step="cancel_stops", accepted=handle.accepted, cancel_code=answer.return_code,
            status=result.status, moving_speed=moving, speed_after=self.speed(),
            feedback=None if fb is None else {
                "distance_remaining": fb.distance_remaining,
                "navigation_time": fb.navigation_time.sec + fb.navigation_time.nanosec * 1e-9,
                "recoveries": fb.number_of_recoveries,
                "frame": fb.current_pose.header.frame_id,
                "x": fb.current_pose.pose.position.x})

    def preempt(self):
        first = self.send(*self.goal_xy)
        self.spin_for(5.0)
        second = self.send(self.goal_xy[0] - 1.0, self.goal_xy[1])
        r1 = self.spin_until(first.get_result_async())
        self.spin_for(2.0)
        self.spin_until(second.cancel_goal_async())
        r2 = self.spin_until(second.get_result_async())
        say(step="preempt", first=r1.status, first_msg=r1.result.error_msg, second=r2.status)

    def bad_goals(self):
        out = {}
        for name, (x, y, frame) in {"nan": (float("nan"), 0.0, "map"),
                                    "unknown_frame": (1.0, 1.0, "no_such_frame"),
                                    "obstacle": (4.8, 2.4, "map")}.items():
            handle = self.send(x, y, frame)
            result = self.spin_until(handle.get_result_async())
            out[name] = {"accepted": handle.accepted, "status": result.status,
                         "code": result.result.error_code, "msg": result.result.error_msg}
        say(step="bad_goals", **out)

    def cancel_unknown(self):
        self.cancel.wait_for_service(timeout_sec=TIMEOUT)
        request = CancelGoal.Request()
        request.goal_info.goal_id.uuid = list(uuid.uuid4().bytes)
        answer = self.spin_until(self.cancel.call_async(request))
        say(step="cancel_unknown", code=answer.return_code)


def main():
    rclpy.init()
    probe = Probe(float(sys.argv[1]), float(sys.argv[2]))
    for step in sys.argv[3:]:
        getattr(probe, step)()
    probe.node.destroy_node()
    rclpy.shutdown()


if __name__ == "__main__":
    main()

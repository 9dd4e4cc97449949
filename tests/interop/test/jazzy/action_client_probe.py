"""An rclpy action client against an action server of nav2_msgs/action/Wait, run with the real
ROS 2 Jazzy's Python. Each step prints one JSON line; the tests read them.

  action_client_probe.py ACTION STEP...   STEP: feedback_cancel | preempt | reject |
                                                 cancel_unknown | result_unknown | expire
"""
import json
import sys
import time
import uuid

import rclpy
from action_msgs.msg import GoalStatus
from action_msgs.srv import CancelGoal
from builtin_interfaces.msg import Duration
from nav2_msgs.action import Wait
from rclpy.action import ActionClient
from rclpy.executors import SingleThreadedExecutor

TIMEOUT = 60.0


def say(**kw):
    print(json.dumps(kw), flush=True)


class Probe:
    def __init__(self, action):
        self.node = rclpy.create_node("action_probe")
        self.executor = SingleThreadedExecutor()
        self.executor.add_node(self.node)
        self.client = ActionClient(self.node, Wait, action)
        self.cancel = self.node.create_client(CancelGoal, action + "/_action/cancel_goal")
        self.result = self.node.create_client(Wait.Impl.GetResultService,
                                              action + "/_action/get_result")
        if not self.client.wait_for_server(timeout_sec=TIMEOUT):
            say(step="wait_for_server", ok=False)
            sys.exit(2)
        self.feedback = {}

    def spin_until(self, future, timeout=TIMEOUT):
        self.executor.spin_until_future_complete(future, timeout_sec=timeout)
        if not future.done():
            raise RuntimeError("no answer within %s s" % timeout)
        return future.result()

    def send(self, seconds, nanosec=0):
        goal = Wait.Goal(time=Duration(sec=seconds, nanosec=nanosec))
        key = len(self.feedback)
        self.feedback[key] = []
        handle = self.spin_until(self.client.send_goal_async(
            goal, feedback_callback=lambda m: self.feedback[key].append(
                m.feedback.time_left.sec + m.feedback.time_left.nanosec * 1e-9)))
        return key, handle

    def feedback_cancel(self):
        key, handle = self.send(30)
        deadline = time.monotonic() + TIMEOUT
        while len(self.feedback[key]) < 2 and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.1)
        answer = self.spin_until(handle.cancel_goal_async())
        result = self.spin_until(handle.get_result_async())
        say(step="feedback_cancel", accepted=handle.accepted, feedback=self.feedback[key][:5],
            cancel_code=answer.return_code, canceling=len(answer.goals_canceling),
            status=result.status)

    def preempt(self):
        _, first = self.send(30)
        _, second = self.send(0, 300000000)
        r2 = self.spin_until(second.get_result_async())
        r1 = self.spin_until(first.get_result_async())
        say(step="preempt", first=r1.status, second=r2.status,
            waited=r2.result.total_elapsed_time.sec + r2.result.total_elapsed_time.nanosec * 1e-9)

    def reject(self):
        _, handle = self.send(-5)
        say(step="reject", accepted=handle.accepted)

    def cancel_unknown(self):
        self.cancel.wait_for_service(timeout_sec=TIMEOUT)
        request = CancelGoal.Request()
        request.goal_info.goal_id.uuid = list(uuid.uuid4().bytes)
        answer = self.spin_until(self.cancel.call_async(request))
        say(step="cancel_unknown", code=answer.return_code, canceling=len(answer.goals_canceling))

    def result_unknown(self):
        self.result.wait_for_service(timeout_sec=TIMEOUT)
        request = Wait.Impl.GetResultService.Request()
        request.goal_id.uuid = list(uuid.uuid4().bytes)
        answer = self.spin_until(self.result.call_async(request))
        say(step="result_unknown", status=answer.status)

    def expire(self):
        _, handle = self.send(0, 100000000)
        first = self.spin_until(handle.get_result_async())
        # The server keeps the result for its result_timeout, then forgets the goal.
        request = Wait.Impl.GetResultService.Request()
        request.goal_id = handle.goal_id
        deadline = time.monotonic() + TIMEOUT
        later = first.status
        while later != GoalStatus.STATUS_UNKNOWN and time.monotonic() < deadline:
            later = self.spin_until(self.result.call_async(request)).status
            self.executor.spin_once(timeout_sec=0.2)
        say(step="expire", first=first.status, later=later)


def main():
    rclpy.init()
    probe = Probe(sys.argv[1])
    for step in sys.argv[2:]:
        getattr(probe, step)()
    probe.node.destroy_node()
    rclpy.shutdown()


if __name__ == "__main__":
    main()

"""ROS 2 actions between Veer and the real ROS 2 Jazzy (../shared/tools/ros2-jazzy).

Veer's action server is veer_demo::Waiter (`veer run veer_runtime veer_demo::Waiter`, the action
/wait of type nav2_msgs/action/Wait); Jazzy's side is the `ros2 action` CLI and rclpy's
ActionClient (jazzy/action_client_probe.py). The other direction: `veer action send_goal`
against an rclpy ActionServer (jazzy/wait_server.py).

Both of Jazzy's RMWs see Veer's actions (`ros2 action list -t`, `ros2 action info -t`). Goals go
through services, and services do not work between rmw_cyclonedds_cpp and a Fast DDS peer
(rmw_cyclonedds issue 184: the two correlate requests and replies differently; see
ros2-interop.md): with rmw_cyclonedds_cpp the test checks the graph.
"""
import json
import unittest

import interop_support as s
import jazzy_support as jz

ACTION_TYPE = "nav2_msgs/action/Wait"
CANCELED, SUCCEEDED, ABORTED, UNKNOWN = 5, 4, 6, 0


def probe_steps(jenv, *steps, timeout=180):
    r = s.run(["python3", jz.script("action_client_probe.py"), "/wait"] + list(steps), jenv,
              timeout=timeout)
    out = {}
    for line in r.stdout.splitlines():
        try:
            item = json.loads(line)
        except ValueError:
            continue
        out[item["step"]] = item
    return r, out


class JazzyAgainstVeerServer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        jz.env_sh()
        cls.lease = s.DomainLease()
        cls.addClassCleanup(cls.lease.release)
        cls.env = jz.veer_env(cls.lease.id)
        cls.veer = s.Proc(["veer", "run", "veer_runtime", "veer_demo::Waiter", "-p",
                           "result_timeout:=2.0", "-p", "max_wait:=60.0"], cls.env,
                          name="veer run Waiter")
        cls.addClassCleanup(cls.veer.stop)

    def jazzy(self, rmw):
        jenv = jz.env(self.lease.id, rmw)
        self.addCleanup(jz.stop_daemon, jenv)
        return jenv

    def assert_graph(self, rmw):
        jenv = self.jazzy(rmw)
        listed = jz.ros2_until(["action", "list", "-t"], jenv, lambda out: "/wait [" in out)
        self.assertIn("/wait [%s]" % ACTION_TYPE, listed, rmw + ": " + listed)
        info = jz.ros2_until(["action", "info", "-t", "/wait"], jenv,
                             lambda out: "Action servers: 1" in out)
        self.assertIn("Action servers: 1", info, rmw + ": " + info)
        self.assertIn("/waiter [%s]" % ACTION_TYPE, info, rmw + ": " + info)

    def test_fastrtps_list_and_info(self):
        self.assert_graph("rmw_fastrtps_cpp")

    def test_cyclonedds_list_and_info(self):
        self.assert_graph("rmw_cyclonedds_cpp")

    def test_fastrtps_rclpy_client_feedback_cancel_preempt(self):
        r, out = probe_steps(self.jazzy("rmw_fastrtps_cpp"), "feedback_cancel", "preempt")
        self.assertIn("feedback_cancel", out, r.stdout + r.stderr + self.veer.output()[-3000:])
        fc = out["feedback_cancel"]
        self.assertTrue(fc["accepted"])
        self.assertGreaterEqual(len(fc["feedback"]), 2)
        self.assertTrue(all(0 < left <= 30 for left in fc["feedback"]), fc)
        self.assertEqual(fc["cancel_code"], 0)
        self.assertEqual(fc["canceling"], 1)
        self.assertEqual(fc["status"], CANCELED)
        pre = out["preempt"]
        self.assertEqual(pre["first"], ABORTED, pre)  # preempted, as Nav2's servers end it
        self.assertEqual(pre["second"], SUCCEEDED, pre)
        self.assertGreaterEqual(pre["waited"], 0.3)

    def test_fastrtps_bad_requests_get_rcl_action_answers(self):
        r, out = probe_steps(self.jazzy("rmw_fastrtps_cpp"), "reject", "cancel_unknown",
                             "result_unknown", "expire")
        self.assertEqual(set(out), {"reject", "cancel_unknown", "result_unknown", "expire"},
                         r.stdout + r.stderr)
        self.assertFalse(out["reject"]["accepted"])
        self.assertEqual(out["cancel_unknown"]["code"], 2)  # ERROR_UNKNOWN_GOAL_ID
        self.assertEqual(out["cancel_unknown"]["canceling"], 0)
        self.assertEqual(out["result_unknown"]["status"], UNKNOWN)
        self.assertEqual(out["expire"]["first"], SUCCEEDED)
        self.assertEqual(out["expire"]["later"], UNKNOWN)  # result_timeout:=2.0 passed
        log = self.veer.output()
        self.assertIn("rejected", log)
        self.assertIn("ERROR_UNKNOWN_GOAL_ID", log)

    def test_fastrtps_ros2_action_send_goal_with_feedback(self):
        r = jz.ros2(["action", "send_goal", "--feedback", "/wait", ACTION_TYPE,
                     "{time: {sec: 1}}"], self.jazzy("rmw_fastrtps_cpp"), timeout=120)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("Goal accepted with ID", r.stdout)
        self.assertIn("Feedback:", r.stdout)
        self.assertIn("time_left", r.stdout)
        self.assertIn("Goal finished with status: SUCCEEDED", r.stdout)


class VeerClientAgainstRclpyServer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        jz.env_sh()
        cls.lease = s.DomainLease()
        cls.addClassCleanup(cls.lease.release)
        cls.env = jz.veer_env(cls.lease.id)
        jenv = jz.env(cls.lease.id, "rmw_fastrtps_cpp")
        cls.server = s.Proc(["python3", jz.script("wait_server.py"), "/py_wait"], jenv,
                            name="rclpy wait server")
        cls.addClassCleanup(cls.server.stop)
        if cls.server.wait_for(lambda line: "ready" in line, 60) is None:
            raise RuntimeError("the rclpy server did not start: " + cls.server.output())

    def test_list_info_and_send_goal_with_feedback(self):
        for _ in range(3):  # discovery has no end marker: look again until it is there
            r = s.run(["veer", "action", "list", "-t", "--wait", "5"], self.env)
            if "/py_wait [" in r.stdout:
                break
        self.assertIn("/py_wait [%s]" % ACTION_TYPE, r.stdout, r.stdout + r.stderr)
        for _ in range(3):  # the nodes of the graph come a little after the topics
            r = s.run(["veer", "action", "info", "-t", "/py_wait", "--wait", "5"], self.env)
            if "Action servers: 1" in r.stdout:
                break
        self.assertIn("Action servers: 1", r.stdout, r.stdout + r.stderr)
        self.assertIn("Action clients: 0", r.stdout)
        self.assertIn("/py_waiter [%s]" % ACTION_TYPE, r.stdout)
        r = s.run(["veer", "action", "send_goal", "--feedback", "/py_wait", ACTION_TYPE,
                   "{time: {sec: 1}}"], self.env, timeout=120)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("Goal accepted with ID", r.stdout)
        self.assertIn("Feedback:", r.stdout)
        self.assertIn("time_left", r.stdout)
        self.assertIn("Goal finished with status: SUCCEEDED", r.stdout)

    def test_cancel_on_timeout_ends_canceled(self):
        r = s.run(["veer", "action", "send_goal", "--timeout", "1", "/py_wait", ACTION_TYPE,
                   "{time: {sec: 30}}"], self.env, timeout=120)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("canceling the goal", r.stdout)
        self.assertIn("Goal finished with status: CANCELED", r.stdout)

    def test_bad_goal_is_a_clear_error(self):
        r = s.run(["veer", "action", "send_goal", "/py_wait", ACTION_TYPE, "{tme: {sec: 1}}"],
                  self.env)
        self.assertEqual(r.returncode, 1)
        self.assertIn("tme", r.stderr)
        r = s.run(["veer", "action", "send_goal", "/py_wait", "nav2_msgs/action/Nope", "{}"],
                  self.env)
        self.assertEqual(r.returncode, 1)
        self.assertIn("nav2_msgs/action/Nope", r.stderr)


if __name__ == "__main__":
    unittest.main()

"""A managed Veer node (veer_demo::Waiter, veer_runtime/lifecycle.hpp) against the real ROS 2
Jazzy's `ros2 lifecycle` (../shared/tools/ros2-jazzy, rmw_fastrtps_cpp: the lifecycle is
services, which do not work between rmw_cyclonedds_cpp and a Fast DDS peer).

`ros2 lifecycle nodes` finds it, `get` reads its state, `list` its transitions, `set` moves it;
a transition the state does not have is refused; deactivated, it rejects goals (`ros2 action
send_goal`), active again, it takes them.
"""
import time
import unittest

import interop_support as s
import jazzy_support as jz


class JazzyLifecycleAgainstVeer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        jz.env_sh()
        cls.lease = s.DomainLease()
        cls.addClassCleanup(cls.lease.release)
        cls.env = jz.veer_env(cls.lease.id)
        cls.veer = s.Proc(["veer", "run", "veer_runtime", "veer_demo::Waiter"], cls.env,
                          name="veer run Waiter")
        cls.addClassCleanup(cls.veer.stop)
        cls.jenv = jz.env(cls.lease.id, "rmw_fastrtps_cpp")
        cls.addClassCleanup(jz.stop_daemon, cls.jenv)

    def lifecycle(self, *args):
        """`ros2 lifecycle ARGS`, again while its daemon's graph does not have the node yet (it
        then answers "Node not found" and does nothing)."""
        deadline = time.monotonic() + 60
        while True:
            r = jz.ros2(["lifecycle"] + list(args), self.jenv)
            if "Node not found" not in r.stdout + r.stderr or time.monotonic() > deadline:
                return r

    def test_nodes_get_list_set(self):
        nodes = jz.ros2_until(["lifecycle", "nodes"], self.jenv, lambda out: "/waiter" in out)
        self.assertIn("/waiter", nodes)
        self.assertIn("active [3]", self.lifecycle("get", "/waiter").stdout)
        listed = self.lifecycle("list", "/waiter").stdout
        self.assertIn("deactivate [4]", listed)
        self.assertIn("shutdown [7]", listed)

        r = self.lifecycle("set", "/waiter", "deactivate")
        self.assertIn("Transitioning successful", r.stdout, r.stdout + r.stderr)
        self.assertIn("inactive [2]", self.lifecycle("get", "/waiter").stdout)
        goal = jz.ros2(["action", "send_goal", "/wait", "nav2_msgs/action/Wait",
                        "{time: {sec: 0, nanosec: 100000000}}"], self.jenv, timeout=120)
        self.assertIn("Goal was rejected", goal.stdout, goal.stdout + goal.stderr)
        self.assertIn("not active", self.veer.output())

        # configure is not a transition of inactive: refused, the state stays.
        r = self.lifecycle("set", "/waiter", "configure")
        self.assertNotIn("Transitioning successful", r.stdout + r.stderr)
        self.assertIn("inactive [2]", self.lifecycle("get", "/waiter").stdout)

        r = self.lifecycle("set", "/waiter", "activate")
        self.assertIn("Transitioning successful", r.stdout, r.stdout + r.stderr)
        goal = jz.ros2(["action", "send_goal", "/wait", "nav2_msgs/action/Wait",
                        "{time: {sec: 0, nanosec: 100000000}}"], self.jenv, timeout=120)
        self.assertIn("Goal finished with status: SUCCEEDED", goal.stdout,
                      goal.stdout + goal.stderr)


if __name__ == "__main__":
    unittest.main()

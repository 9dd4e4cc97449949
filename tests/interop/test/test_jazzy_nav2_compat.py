"""Veer under Nav2's names (launch-scripts/nav2_compat.launch.yaml: bt_navigator, planner_server,
controller_server, behavior_server, amcl, the costmaps, lifecycle_manager_navigation and
lifecycle_manager_localization; live, real time, AMCL on the paper's case 1 world), driven by the
real ROS 2 Jazzy's nav2_simple_commander with its defaults (../shared/tools/ros2-jazzy,
rmw_fastrtps_cpp: goals and lifecycle are services, which do not work between
rmw_cyclonedds_cpp and a Fast DDS peer; test_jazzy_actions.py).

`ros2 lifecycle nodes` lists the managed nodes, every one active once the managers have brought
them up; then jazzy/nav2_compat_commander.py: setInitialPose, waitUntilNav2Active(), the
navigation manager's is_active, getPath, getPathThroughPoses, clearAllCostmaps,
followWaypoints, goThroughPoses, a goToPose it cancels, a goToPose to the world's goal that SUCCEEDS (and the
simulator's ground truth finds the robot there), spin() and backup() with BasicNavigator's
defaults and a wait goal (rclpy's ActionClient: Jazzy's BasicNavigator has no wait()), each
SUCCEEDED with feedback, and lifecycleShutdown, after which
bt_navigator is finalized.
"""
import json
import os
import re
import unittest

import interop_support as s
import jazzy_support as jz

START = (1.0, 3.0)  # the paper's case 1 start
GOAL = (9.0, 3.0)  # and its goal
MANAGED = ("/amcl", "/global_costmap", "/local_costmap", "/planner_server", "/controller_server",
           "/behavior_server", "/bt_navigator")


class JazzyNav2Compat(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        jz.env_sh()
        jz.launch_stack(cls, os.path.join(s.REPO, "launch-scripts", "nav2_compat.launch.yaml"),
                        "veer-jazzy-nav2-")
        cls.jenv = jz.env(cls.lease.id, "rmw_fastrtps_cpp")
        cls.addClassCleanup(jz.stop_daemon, cls.jenv)

    def test_basic_navigator_with_its_defaults(self):
        nodes = jz.ros2_until(["lifecycle", "nodes"], self.jenv,
                              lambda out: all(n in out for n in MANAGED))
        for n in MANAGED:
            self.assertIn(n, nodes)
        self.assertTrue(s.wait_until(
            lambda: "active [3]" in jz.ros2(["lifecycle", "get", "/bt_navigator"],
                                            self.jenv).stdout, 120), self.stack.output()[-3000:])

        r = s.run(["python3", jz.script("nav2_compat_commander.py"), str(START[0]), str(START[1]),
                   str(GOAL[0]), str(GOAL[1])], self.jenv, timeout=900)
        self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-3000:] +
                         self.stack.output()[-3000:])
        out = json.loads(r.stdout.strip().splitlines()[-1])
        self.assertTrue(out["is_active"], out)
        self.assertGreater(out["path_poses"], 10, out)
        self.assertGreater(out["through_poses"], out["path_poses"] // 2, out)
        last = out["through_last"]
        self.assertLess(abs(last[0] - GOAL[0]) + abs(last[1] - GOAL[1]), 0.6, out)
        self.assertEqual(out["waypoints"], "TaskResult.SUCCEEDED", out)
        self.assertEqual(out["missed"], [], out)
        self.assertEqual(out["through"], "TaskResult.SUCCEEDED", out)
        self.assertGreater(out["through_feedback"], 0, out)
        self.assertEqual(out["canceled"], "TaskResult.CANCELED", out)
        self.assertEqual(out["result"], "TaskResult.SUCCEEDED", out)
        self.assertGreater(out["feedback"], 0, out)
        for behavior in ("spin", "backup"):
            self.assertTrue(out[behavior + "_accepted"], out)
            self.assertEqual(out[behavior], "TaskResult.SUCCEEDED", out)
            self.assertGreater(out[behavior + "_feedback"], 0, out)
        self.assertTrue(out["wait"], out)
        self.assertGreater(out["wait_feedback"], 0, out)
        self.assertEqual(out["after_shutdown"], "finalized", out)
        log = self.stack.output()
        self.assertIn("manage_nodes: STARTUP done", log)
        self.assertIn("manage_nodes: SHUTDOWN done", log)
        # The simulator's ground truth: the robot stands within the navigator's 0.25 m of the
        # world's goal and the backup's 0.15 m, give or take AMCL's error, and nothing collided. (The navigator and the
        # controller judge by AMCL's estimate, a few cm off the truth: whether the simulator's
        # own check, 0.25 m on the truth, ended the run too is a matter of those cm.)
        status = s.run(["veer", "topic", "echo", "/sim/status", "--once", "--timeout", "30"],
                       self.env, timeout=60)
        m = re.search(r"distance_to_goal: ([0-9.eE+-]+)", status.stdout)
        self.assertIsNotNone(m, status.stdout + status.stderr)
        self.assertLess(float(m.group(1)), 0.5, status.stdout)
        outcome = re.search(r"outcome: (\d+)", status.stdout)
        self.assertIn(int(outcome.group(1)), (0, 1), status.stdout)  # RUNNING or SUCCEEDED

if __name__ == "__main__":
    unittest.main()

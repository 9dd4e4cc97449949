"""Nav2's navigate_to_pose action of Veer's navigator, driven by the real ROS 2 Jazzy
(../shared/tools/ros2-jazzy) on the live simulated stack (scenario_nav.launch.yaml on the paper's
case 1 world, real time).

`ros2 action list -t` and `ros2 action info -t` (both RMWs), then with rmw_fastrtps_cpp: an rclpy
ActionClient (jazzy/navigate_probe.py) sees feedback while the robot drives, cancels and sees the
robot stop, preempts a goal with a second one; a goal with a NaN, one in an unknown frame and one
in an obstacle end ABORTED with Nav2's error codes; nav2_simple_commander follows two waypoints (follow_waypoints); its getPath gets a path from the planner's compute_path_to_pose (and
GOAL_OUTSIDE_MAP for a goal off the map); `ros2 action send_goal --feedback` drives the robot
1 m ahead;
and last Nav2's nav2_simple_commander (jazzy/simple_commander_goto.py: goToPose, getFeedback,
isTaskComplete, getResult) drives it across the world to 0.6 m short of the world's goal, where
the simulator's ground truth (/sim/status) finds it. (Goals need services, which do not
work between rmw_cyclonedds_cpp and a Fast DDS peer: test_jazzy_actions.py.)
"""
import json
import os
import re
import unittest

import interop_support as s
import jazzy_support as jz

NAV_TYPE = "nav2_msgs/action/NavigateToPose"
GOAL = (9.0, 3.0)  # the paper's case 1 goal
AHEAD = (2.0, 3.0)  # 1 m ahead of the world's start (1, 3)
# 0.6 m short of the world's goal: the simulator ends the run (and, live, stops its clock) when
# the robot reaches the world's goal, before the navigator can see it (requests-24.md).
SHORT = (GOAL[0] - 0.6, GOAL[1])
CANCELED, SUCCEEDED, ABORTED = 5, 4, 6
GOAL_OUTSIDE_MAP, TF_ERROR, GOAL_OCCUPIED = 204, 202, 206  # ComputePathToPose's codes


class JazzyNavigateToPose(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        jz.env_sh()
        jz.launch_stack(cls, os.path.join(s.REPO, "launch-scripts", "scenario_nav.launch.yaml"),
                       "veer-jazzy-nav-")
        cls.jenv = jz.env(cls.lease.id, "rmw_fastrtps_cpp")

    def setUp(self):
        self.assertTrue(self.stack.alive(), "the stack exited:\n" + self.stack.output()[-3000:])

    def probe(self, *steps, timeout=400):
        r = s.run(["python3", jz.script("navigate_probe.py"), str(GOAL[0]), str(GOAL[1])] +
                  list(steps), self.jenv, timeout=timeout)
        out = {}
        for line in r.stdout.splitlines():
            try:
                item = json.loads(line)
            except ValueError:
                continue
            out[item["step"]] = item
        self.assertEqual(set(out), set(steps), r.stdout + r.stderr +
                         self.stack.output()[-3000:])
        return out

    def test_a_list_and_info_on_both_rmws(self):
        for rmw in jz.RMWS:
            jenv = jz.env(self.lease.id, rmw)
            self.addCleanup(jz.stop_daemon, jenv)
            listed = jz.ros2_until(["action", "list", "-t"], jenv,
                                   lambda out: "/navigate_to_pose [" in out)
            self.assertIn("/navigate_to_pose [%s]" % NAV_TYPE, listed, rmw)
            info = jz.ros2_until(["action", "info", "-t", "/navigate_to_pose"], jenv,
                                 lambda out: "Action servers: 1" in out)
            self.assertIn("Action servers: 1", info, rmw + ": " + info)
            self.assertIn("/navigator [%s]" % NAV_TYPE, info, rmw + ": " + info)

    def test_b_bad_goals_end_aborted_with_nav2_codes(self):
        out = self.probe("bad_goals", "cancel_unknown")
        bad = out["bad_goals"]
        for name, code in (("nan", GOAL_OUTSIDE_MAP), ("unknown_frame", TF_ERROR),
                           ("obstacle", GOAL_OCCUPIED)):
            self.assertTrue(bad[name]["accepted"], bad)
            self.assertEqual(bad[name]["status"], ABORTED, bad)
            self.assertEqual(bad[name]["code"], code, bad)
            self.assertIn("goal rejected", bad[name]["msg"])
        self.assertEqual(out["cancel_unknown"]["code"], 2)  # ERROR_UNKNOWN_GOAL_ID
        self.assertIn("goal rejected", self.stack.output())

    def test_c_feedback_cancel_stops_the_robot_and_a_goal_preempts(self):
        out = self.probe("cancel_stops", "preempt")
        c = out["cancel_stops"]
        self.assertTrue(c["accepted"])
        self.assertIsNotNone(c["feedback"], c)
        self.assertEqual(c["feedback"]["frame"], "map")
        self.assertGreater(c["feedback"]["distance_remaining"], 0.5)
        self.assertGreater(c["feedback"]["navigation_time"], 0.0)
        self.assertGreater(c["moving_speed"], 0.05)
        self.assertEqual(c["cancel_code"], 0)
        self.assertEqual(c["status"], CANCELED)
        self.assertLess(c["speed_after"], 0.01, c)
        p = out["preempt"]
        self.assertEqual(p["first"], ABORTED, p)
        self.assertEqual(p["first_msg"], "preempted by a new goal")
        self.assertEqual(p["second"], CANCELED, p)

    def test_w_simple_commander_follows_waypoints(self):
        r = s.run(["python3", jz.script("simple_commander_waypoints.py"), "2.0", "3.0", "1.5",
                   "3.0"], self.jenv, timeout=400)
        self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-3000:] +
                         self.stack.output()[-3000:])
        out = json.loads(r.stdout.strip().splitlines()[-1])
        self.assertEqual(out["result"], "TaskResult.SUCCEEDED")
        self.assertEqual(out["missed"], [])
        self.assertEqual(out["waypoints"], [0, 1], out)

    def test_x_simple_commander_get_path(self):
        r = s.run(["python3", jz.script("simple_commander_path.py"), str(GOAL[0]), str(GOAL[1])],
                  self.jenv, timeout=300)
        self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-3000:])
        out = json.loads(r.stdout.strip().splitlines()[-1])
        self.assertGreater(out["poses"], 10, out)
        self.assertEqual(out["frame"], "map")
        self.assertLess(abs(out["last"][0] - GOAL[0]) + abs(out["last"][1] - GOAL[1]), 0.6, out)
        self.assertEqual(out["off_status"], ABORTED, out)
        self.assertEqual(out["off_code"], GOAL_OUTSIDE_MAP, out)

    def test_y_ros2_action_send_goal_with_feedback(self):
        goal = ("{pose: {header: {frame_id: map}, pose: {position: {x: %s, y: %s}, "
                "orientation: {w: 1.0}}}}" % AHEAD)
        r = jz.ros2(["action", "send_goal", "--feedback", "/navigate_to_pose", NAV_TYPE, goal],
                    self.jenv, timeout=300)
        self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr)
        self.assertIn("Goal accepted with ID", r.stdout)
        self.assertIn("distance_remaining", r.stdout)
        self.assertIn("Goal finished with status: SUCCEEDED", r.stdout,
                      r.stdout[-3000:] + self.stack.output()[-3000:])

    def test_z_simple_commander_drives_the_robot_across_the_world(self):
        r = s.run(["python3", jz.script("simple_commander_goto.py"), str(SHORT[0]),
                   str(SHORT[1])], self.jenv, timeout=600)
        self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-3000:] +
                         self.stack.output()[-3000:])
        out = json.loads(r.stdout.strip().splitlines()[-1])
        self.assertEqual(out["result"], "TaskResult.SUCCEEDED")
        self.assertGreater(out["feedback"], 0)
        self.assertLess(out["least_distance_remaining"], 1.0)
        # The simulator's ground truth: the robot stands where the script sent it, 0.6 m from
        # the world's goal (within the navigator's 0.25 m tolerance), and the run goes on.
        status = s.run(["veer", "topic", "echo", "/sim/status", "--once", "--timeout", "30"],
                       self.env, timeout=60)
        m = re.search(r"distance_to_goal: ([0-9.eE+-]+)", status.stdout)
        self.assertIsNotNone(m, status.stdout + status.stderr)
        self.assertLess(abs(float(m.group(1)) - 0.6), 0.3, status.stdout)
        self.assertIn("outcome: 0", status.stdout)  # RUNNING: nothing collided


if __name__ == "__main__":
    unittest.main()

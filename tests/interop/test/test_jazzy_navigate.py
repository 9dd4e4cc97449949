"""Nav2's navigate_to_pose action of Veer's navigator, driven by the real ROS 2 Jazzy
(../shared/tools/ros2-jazzy) on the live simulated stack (scenario_nav.launch.yaml on the paper's
case 1 world, real time).

`ros2 action list -t` and `ros2 action info -t` (both RMWs), then with rmw_fastrtps_cpp: an rclpy
ActionClient (jazzy/navigate_probe.py) sees feedback while the robot drives, cancels and sees the
robot stop, preempts a goal with a second one; `ros2 lifecycle nodes` lists the managed
components, and the DWA controller deactivated while driving sends a zero command within its
transition and the robot stops (jazzy/controller_deactivate_probe.py); a goal with a NaN, one in an unknown frame and one
in an obstacle end ABORTED with Nav2's error codes; nav2_simple_commander follows two waypoints (follow_waypoints); its getPath gets a path from the planner's compute_path_to_pose (and
GOAL_OUTSIDE_MAP for a goal off the map); `ros2 action send_goal --feedback` drives the robot
1 m ahead;
and last Nav2's nav2_simple_commander (jazzy/simple_commander_goto.py: goToPose, getFeedback,
isTaskComplete, getResult) drives it across the world to the world's goal: the script's task
SUCCEEDS (the simulator's clock goes on after the run's outcome, so the navigator sees the goal
reached too) and the simulator's outcome (/sim/status) is SUCCEEDED. (Goals need services, which do not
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
CANCELED, SUCCEEDED, ABORTED = 5, 4, 6
MANAGED = ("/dwa_controller", "/global_costmap", "/local_costmap", "/planner", "/navigator")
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

    def test_d_deactivated_controller_stops_the_robot_within_one_control_period(self):
        nodes = jz.ros2_until(["lifecycle", "nodes"], self.jenv,
                              lambda out: all(n in out for n in MANAGED))
        self.addCleanup(jz.stop_daemon, self.jenv)
        for n in MANAGED:
            self.assertIn(n, nodes)
        r = s.run(["python3", jz.script("controller_deactivate_probe.py"), str(GOAL[0]),
                   str(GOAL[1])], self.jenv, timeout=400)
        self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-3000:])
        out = json.loads(r.stdout.strip().splitlines()[-1])
        self.assertTrue(out["moving"], out)
        self.assertTrue(out["deactivated"], out)
        stamps = {(a, b): t for a, b, t in out["events"]}
        began, done = stamps[("active", "deactivating")], stamps[("deactivating", "inactive")]
        # The zero command goes out inside the transition (on_deactivate), which takes less
        # than one control period (20 Hz) of the controller's sim time.
        self.assertLessEqual(done - began, 50_000_000, out)
        # The controller's commands come in order (one writer): the last is zero, and so is
        # every one that came after the transition had answered.
        cmds = out["cmds"]
        self.assertTrue(cmds, out)
        self.assertEqual(cmds[-1][:2], [0.0, 0.0], out)
        self.assertEqual([c for c in cmds if c[2] == "after" and c[:2] != [0.0, 0.0]], [], out)
        self.assertLess(abs(out["truth_v"]), 0.01, out)  # the robot stands
        self.assertEqual(out["state"], "inactive")
        self.assertTrue(out["reactivated"], out)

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
        r = s.run(["python3", jz.script("simple_commander_goto.py"), str(GOAL[0]),
                   str(GOAL[1])], self.jenv, timeout=600)
        self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-3000:] +
                         self.stack.output()[-3000:])
        out = json.loads(r.stdout.strip().splitlines()[-1])
        self.assertEqual(out["result"], "TaskResult.SUCCEEDED")
        self.assertGreater(out["feedback"], 0)
        self.assertLess(out["least_distance_remaining"], 1.0)
        # The simulator's ground truth: the run ended at the world's goal.
        status = s.run(["veer", "topic", "echo", "/sim/status", "--once", "--timeout", "30"],
                       self.env, timeout=60)
        m = re.search(r"outcome: (\d+)", status.stdout)
        self.assertIsNotNone(m, status.stdout + status.stderr)
        self.assertEqual(int(m.group(1)), 1, status.stdout)  # SUCCEEDED
        m = re.search(r"distance_to_goal: ([0-9.eE+-]+)", status.stdout)
        self.assertLess(float(m.group(1)), 0.3, status.stdout)
        self.assertEqual(self.stack.output().count("run ended at"), 1, "the outcome once")


if __name__ == "__main__":
    unittest.main()

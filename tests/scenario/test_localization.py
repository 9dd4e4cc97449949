"""AMCL and SLAM in the simulator, the stack driving on the pose they give (issue 7,
"Simulation"): localization error against the ground truth, kidnapped robots, global
localization from a uniform spread, a SLAM run."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_scenario import PAPER, REPO, ScenarioBase, world  # noqa: E402

AMCL = os.path.join(REPO, "launch-scripts", "scenario_amcl.launch.yaml")
SLAM = os.path.join(REPO, "launch-scripts", "scenario_slam.launch.yaml")
AMCL_SLAM_MAP = os.path.join(REPO, "launch-scripts", "scenario_amcl_slam_map.launch.yaml")
LOCALIZATION_KEYS = ["localization_rmse_m", "localization_max_m", "localization_rmse_yaw_rad",
                     "localization_max_yaw_rad", "kidnap_recovery_s"]


def found_at(rows, since=0.0):
    """The first time from `since` on after which every row's estimate is within 0.2 m and
    0.2 rad of the truth (the runner's kidnap_recovery_s bound), or None."""
    t_found = None
    for row, (e, ey) in zip(rows, pose_errors(rows)):
        if float(row["t"]) < since:
            continue
        if e < 0.2 and ey < 0.2:
            t_found = float(row["t"]) if t_found is None else t_found
        else:
            t_found = None
    return t_found


def pose_errors(rows):
    return [(math.hypot(float(r["x_est"]) - float(r["x"]), float(r["y_est"]) - float(r["y"])),
             abs(math.remainder(float(r["yaw_est"]) - float(r["yaw"]), 2 * math.pi)))
            for r in rows]


class LocalizationTest(ScenarioBase):
    def paper_case(self, case, *args, stack=AMCL):
        world_file = os.path.join(PAPER, "paper_case%d.yaml" % case)
        if not os.path.exists(world_file):
            self.skipTest("no shared scenarios at " + PAPER)
        params = [os.path.join(REPO, "params", "robot_paper.yaml"),
                  os.path.join(REPO, "params", "paper_case%d.yaml" % case)]
        return self.run_world(world_file, "--stack", stack, "--params", *params, *args,
                              timeout=300)

    def paper_case_1(self, *args):
        return self.paper_case(1, *args)

    def global_stack(self):
        """scenario_amcl.launch.yaml with AMCL given no start pose: global localization when
        the map arrives."""
        with open(AMCL) as f:
            text = f.read()
        text = text.replace("$(dirname)/../params", os.path.join(REPO, "params"))
        amcl_params = """          name: amcl
          param:
            - from: $(var robot_params)
            - name: set_initial_pose
              value: false
            - name: global_localization_on_start
              value: true
"""
        before = """          name: amcl
          param:
            - from: $(var robot_params)
"""
        self.assertIn(before, text)
        path = os.path.join(self.tmp.name, "scenario_amcl_global.launch.yaml")
        with open(path, "w") as f:
            f.write(text.replace(before, amcl_params))
        return path

    def test_amcl_from_the_known_start_meets_the_target_on_paper_case_1(self):
        proc, r, out = self.paper_case_1()
        self.assertEqual(r["outcome"], "succeeded", proc.stderr[-2000:])
        self.assertEqual(r["estimated_pose"], "tf map -> base_link")
        for key in LOCALIZATION_KEYS:
            self.assertIn(key, r)
        self.assertLess(r["localization_rmse_m"], 0.05)
        self.assertLess(r["localization_rmse_yaw_rad"], 0.05)
        self.assertIsNone(r["kidnap_recovery_s"], "no kidnapping in this run")
        # The keys are what trajectory.csv says (every row has AMCL's estimate from tf).
        errors = pose_errors(self.read_trajectory(out))
        self.assertAlmostEqual(r["localization_max_m"], max(e for e, _ in errors), places=4)
        rms = math.sqrt(sum(e * e for e, _ in errors) / len(errors))
        self.assertAlmostEqual(r["localization_rmse_m"], rms, delta=2e-3)
        # Not the ground truth in disguise: AMCL is off by something.
        self.assertGreater(r["localization_max_m"], 1e-3)

    def test_a_kidnapped_robot_recovers_within_10_s(self):
        # At 5 s the robot, near (2.8, 3.7), is carried 1.1 m up to (3.0, 4.8) and turned.
        proc, r, out = self.paper_case_1("--kidnap", "5,3.0,4.8,0.0")
        self.assertIsNotNone(r["kidnap"], proc.stderr[-2000:])
        self.assertAlmostEqual(r["kidnap"]["teleported_at_s"], 5.0, delta=0.011)
        rows = self.read_trajectory(out)
        after = [row for row in rows if float(row["t"]) >= 5.0]
        self.assertAlmostEqual(float(after[0]["x"]), 3.0, delta=0.05, msg="the truth jumped")
        self.assertAlmostEqual(float(after[0]["y"]), 4.8, delta=0.05)
        # Right after the jump the estimate is still where the robot was.
        self.assertGreater(pose_errors(after[:2])[0][0], 0.5)
        self.assertIsNotNone(r["kidnap_recovery_s"], "never recovered: " + proc.stderr[-2000:])
        self.assertLess(r["kidnap_recovery_s"], 10.0)
        # Recovered for good: every later row within 0.2 m and 0.2 rad.
        t_rec = 5.0 + r["kidnap_recovery_s"]
        for e, ey in pose_errors([row for row in after if float(row["t"]) >= t_rec - 1e-6]):
            self.assertLess(e, 0.2)
            self.assertLess(ey, 0.2)

    def test_a_robot_kidnapped_2_5_m_recovers_within_10_s(self):
        # At 8 s the robot, near (4.2, 4.0), is carried 2.5 m down to (4.2, 1.5) and turned.
        # Before the lost-robot detection it never recovered: driving on the wrong pose the
        # stack steered into a dead end and stopped, and AMCL got no travel to update on. Now
        # AMCL judges itself lost and updates on every scan (a robot that stands still is in
        # amcl_test's RelocalizesAKidnappedRobotStandingStill).
        proc, r, out = self.paper_case_1("--kidnap", "8,4.2,1.5,0.5")
        self.assertAlmostEqual(r["kidnap"]["teleported_at_s"], 8.0, delta=0.011)
        self.assertIn("localization lost", proc.stderr)
        self.assertIn("localized again", proc.stderr)
        self.assertIsNotNone(r["kidnap_recovery_s"], "never recovered: " + proc.stderr[-2000:])
        self.assertLess(r["kidnap_recovery_s"], 10.0)
        rows = self.read_trajectory(out)
        self.assertAlmostEqual(found_at(rows, 8.0) - 8.0, r["kidnap_recovery_s"], delta=1e-6)

    def test_global_localization_finds_the_robot_and_the_goal(self):
        # No start pose: the particles spread over the room's free space when the map comes.
        # Paper case 3, not case 1: there the start (1, 3, 0) and the goal (9, 3) are each
        # other's mirror image in the rectangular room, and the mirrored pose fits 0.96 of the
        # beams (docs/localization.md).
        proc, r, out = self.paper_case(3, stack=self.global_stack())
        self.assertIn("global localization on start", proc.stderr)
        self.assertIn("localization lost", proc.stderr)
        rows = self.read_trajectory(out)
        t = found_at(rows)
        self.assertIsNotNone(t, "never found: " + proc.stderr[-2000:])
        self.assertLess(t, 10.0)
        self.assertEqual(r["outcome"], "succeeded", proc.stderr[-2000:])

    def test_a_refused_kidnapping_is_an_error(self):
        proc, r, _ = self.paper_case_1("--kidnap", "1,3.0,3.1,0.0")  # into the post at (3, 3.1)
        self.assertEqual(proc.returncode, 1, proc.stderr[-2000:])
        self.assertIn("refused", proc.stderr)
        self.assertIn("obstacle 0", proc.stderr)
        proc, _, _ = self.paper_case_1("--kidnap", "1,2,3")
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn("--kidnap", proc.stderr)

    def test_slam_builds_the_map_the_stack_drives_on_and_amcl_drives_on_it_after(self):
        proc, r, out = self.run_world(world("busy_room"), "--stack", SLAM, timeout=300)
        self.assertEqual(r["outcome"], "succeeded", proc.stderr[-2000:])
        self.assertEqual(r["estimated_pose"], "tf map -> base_link")
        self.assertIsNotNone(r["localization_rmse_m"])
        self.assertLess(r["localization_rmse_m"], 0.1)
        self.assertLess(r["localization_rmse_yaw_rad"], 0.05)
        self.assertGreater(r["localization_max_m"], 0.0, "SLAM's pose, not the ground truth")
        # The run saved SLAM's last map and a parameter file pointing the map server at it; a
        # later run localizes AMCL on that map (the simulator gives none) and drives on it.
        saved = r["saved_map"]
        self.assertTrue(os.path.exists(saved["yaml"]))
        self.assertTrue(os.path.exists(saved["params"]))
        params = [os.path.join(REPO, "params", "robot_paper.yaml"), saved["params"]]
        proc, a, _ = self.run_world(world("busy_room"), "--stack", AMCL_SLAM_MAP, "--params", *params,
                                    out=out + "_amcl", timeout=300)
        self.assertEqual(a["outcome"], "succeeded", proc.stderr[-2000:])
        self.assertIsNone(a["saved_map"])
        self.assertLess(a["localization_rmse_m"], 0.1)
        self.assertIn(saved["yaml"], proc.stderr)
        # Without a saved map that stack stops with the map server's error.
        proc, _, _ = self.run_world(world("busy_room"), "--stack", AMCL_SLAM_MAP, out=out + "_none")
        self.assertEqual(proc.returncode, 1)
        self.assertIn("map_server: no map file given", proc.stderr)


if __name__ == "__main__":
    unittest.main()

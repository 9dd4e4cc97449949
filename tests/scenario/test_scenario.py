"""veer scenario run | suite end to end: outcomes, result files, robot profiles, determinism."""
import csv
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "cli"))
from veer_test_support import REPO, DomainLease, veer  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
WORLDS = os.path.join(HERE, "worlds")
BARN = os.path.join(REPO, "..", "shared", "data", "barn", "barn_000.yaml")

# The runner's own tests drive the robot with the simple go-to-goal controller, whose
# behaviour is plain; the navigation stack has its tests below and in tests/navigation.
GO_TO_GOAL = os.path.join(REPO, "launch-scripts", "scenario_go_to_goal.launch.yaml")
NAV = os.path.join(REPO, "launch-scripts", "scenario_nav.launch.yaml")
PAPER = os.path.join(REPO, "..", "shared", "data", "scenarios")

RESULT_KEYS = ["outcome", "time_to_goal_s", "path_length_m", "min_clearance_m", "collisions",
               "mean_speed_mps", "max_speed_mps", "barn_score", "seed"]
TRAJECTORY_COLUMNS = ["t", "x", "y", "yaw", "x_est", "y_est", "yaw_est", "v_cmd", "w_cmd", "v",
                      "w"]


def world(name):
    return os.path.join(WORLDS, name + ".yaml")


class ScenarioBase(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="veer-scenario-")
        self.env = dict(os.environ)
        # Lockstep runs keep their topics in the process; nothing goes on any network.
        self.env.pop("ROS_DOMAIN_ID", None)

    def tearDown(self):
        self.tmp.cleanup()

    def run_world(self, path, *args, out=None, report=False, env=None, timeout=120):
        out = out or os.path.join(self.tmp.name, os.path.basename(path).split(".")[0])
        cmd = ["scenario", "run", path, "--out", out] + list(args)
        if "--stack" not in args:
            cmd += ["--stack", GO_TO_GOAL]
        if not report:
            cmd.append("--no-report")
        proc = veer(cmd, env or self.env, timeout=timeout)
        result = None
        if os.path.exists(os.path.join(out, "result.json")):
            with open(os.path.join(out, "result.json")) as f:
                result = json.load(f)
        return proc, result, out

    def read_trajectory(self, out):
        with open(os.path.join(out, "trajectory.csv")) as f:
            return list(csv.DictReader(f))


class ScenarioTest(ScenarioBase):
    def test_a_trivially_reachable_goal_succeeds(self):
        proc, r, out = self.run_world(world("reachable"), report=True)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        for key in RESULT_KEYS:
            self.assertIn(key, r)
        self.assertEqual(r["outcome"], "succeeded")
        self.assertEqual(r["collisions"], 0)
        self.assertIsNone(r["barn_score"], "no reference_path_length in this world")
        # 1.75 m from the start to the tolerance circle, straight ahead.
        self.assertAlmostEqual(r["path_length_m"], 1.75, delta=0.05)
        self.assertGreater(r["time_to_goal_s"], 1.75 / 0.6)
        self.assertLessEqual(r["max_speed_mps"], 0.6 + 1e-9)
        self.assertGreater(r["min_clearance_m"], 0.5)
        rows = self.read_trajectory(out)
        self.assertEqual(list(rows[0].keys()), TRAJECTORY_COLUMNS)
        # 20 rows a sim second, from t = 0 to the end.
        self.assertEqual(float(rows[0]["t"]), 0.0)
        self.assertAlmostEqual(float(rows[-1]["t"]), r["time_to_goal_s"], delta=0.051)
        self.assertAlmostEqual(float(rows[1]["t"]), 0.05, delta=1e-9)
        self.assertTrue(all(abs(float(row["y"]) - 2.0) < 1e-6 for row in rows))
        for name in ("report.png", "report.svg"):
            self.assertTrue(os.path.getsize(os.path.join(out, name)) > 10000, name)
        with open(os.path.join(out, "world.json")) as f:
            self.assertEqual(len(json.load(f)["static_obstacles"]), 4, "the four walls")
        self.assertIn("robot_paper.yaml", r["parameter_files"][0])

    def test_an_unreachable_goal_is_aborted_by_the_stack(self):
        proc, r, _ = self.run_world(world("unreachable"))
        self.assertEqual(proc.returncode, 3, proc.stderr)
        self.assertEqual(r["outcome"], "aborted")
        self.assertIn("blocked", r["reason"])
        self.assertIsNone(r["time_to_goal_s"])
        self.assertEqual(r["collisions"], 0)

    def test_driving_into_a_wall_is_a_collision(self):
        params = [os.path.join(REPO, "params", "robot_paper.yaml"),
                  os.path.join(HERE, "ram_the_wall.yaml")]
        proc, r, out = self.run_world(world("unreachable"), "--params", *params)
        self.assertEqual(proc.returncode, 3, proc.stderr)
        self.assertEqual(r["outcome"], "collided")
        self.assertEqual(r["collisions"], 1)
        self.assertEqual(r["min_clearance_m"], 0.0)
        self.assertIn("obstacle 0", r["reason"])
        with open(os.path.join(out, "world.json")) as f:
            w = json.load(f)
        # The front edge (0.25 m ahead) meets the segment's face at x = 2.9.
        self.assertAlmostEqual(w["collision"]["x"], 2.65, delta=0.01)

    def test_a_moving_obstacle_that_hits_the_robot_is_a_collision(self):
        proc, r, _ = self.run_world(world("head_on"))
        self.assertEqual(proc.returncode, 3, proc.stderr)
        self.assertEqual(r["outcome"], "collided")
        self.assertIn("moving obstacle 0", r["reason"])

    def test_a_far_goal_times_out(self):
        proc, r, out = self.run_world(world("far_goal"))
        self.assertEqual(proc.returncode, 3, proc.stderr)
        self.assertEqual(r["outcome"], "timed_out")
        self.assertAlmostEqual(r["sim_time_s"], 3.0, delta=1e-9)
        rows = self.read_trajectory(out)
        self.assertAlmostEqual(float(rows[-1]["t"]), 3.0, delta=1e-9)
        self.assertGreater(float(rows[-1]["x"]), 1.5, "it was on its way")

    def test_the_same_seed_gives_the_same_run_under_load(self):
        args = ["--seed", "42"]
        _, idle, idle_out = self.run_world(world("busy_room"), *args,
                                           out=os.path.join(self.tmp.name, "idle"))
        burners = [subprocess.Popen([sys.executable, "-c", "while True: pass"])
                   for _ in range(3)]
        try:
            _, loaded, loaded_out = self.run_world(world("busy_room"), *args,
                                                   out=os.path.join(self.tmp.name, "loaded"))
        finally:
            for b in burners:
                b.kill()
                b.wait()
        with open(os.path.join(idle_out, "trajectory.csv")) as f:
            a = f.read()
        with open(os.path.join(loaded_out, "trajectory.csv")) as f:
            b = f.read()
        self.assertGreater(len(a.splitlines()), 50)
        self.assertEqual(a, b, "the trajectory depends on the machine's load")
        for key in RESULT_KEYS:
            self.assertEqual(idle[key], loaded[key], key)
        # The noise is real: another seed drives another trajectory.
        _, _, other_out = self.run_world(world("busy_room"), "--seed", "43",
                                         out=os.path.join(self.tmp.name, "other"))
        with open(os.path.join(other_out, "trajectory.csv")) as f:
            self.assertNotEqual(a, f.read())

    def test_a_barn_world_drives_the_barn_robot_without_a_flag(self):
        if not os.path.exists(BARN):
            self.skipTest("no shared BARN data at " + BARN)
        proc, r, out = self.run_world(BARN)
        self.assertIn(proc.returncode, (0, 3), proc.stderr)
        self.assertIn("robot_barn.yaml", r["parameter_files"][0])
        self.assertEqual(r["robot_profile"], "barn")
        self.assertIsNotNone(r["barn_score"])
        self.assertGreaterEqual(r["barn_score"], 0.0)
        self.assertLessEqual(r["barn_score"], 0.5)
        with open(os.path.join(out, "world.json")) as f:
            footprint = json.load(f)["footprint"]
        xs = [p[0] for p in footprint]
        self.assertAlmostEqual(max(xs) - min(xs), 0.508, places=6)

    def test_bad_input_is_named(self):
        bad = os.path.join(self.tmp.name, "bad.yaml")
        with open(bad, "w") as f:
            f.write("name: bad\nrobot:\n  start: {x: 1, y: 1, yaw: 0}\ngoal: {x: 2, y: 2}\n"
                    "obstacles:\n  - {type: blob, x: 1}\n")
        proc, r, _ = self.run_world(bad)
        self.assertEqual(proc.returncode, 1)
        self.assertIn("bad.yaml:6: 'obstacles[0].type'", proc.stderr)
        self.assertIsNone(r)
        proc, _, _ = self.run_world(os.path.join(self.tmp.name, "missing.yaml"))
        self.assertEqual(proc.returncode, 1)
        self.assertIn("missing.yaml", proc.stderr)
        proc, _, _ = self.run_world(world("reachable"), "--params",
                                    os.path.join(self.tmp.name, "nope.yaml"))
        self.assertEqual(proc.returncode, 1)
        self.assertIn("nope.yaml", proc.stderr)
        typo = os.path.join(self.tmp.name, "typo.yaml")
        with open(typo, "w") as f:
            f.write("simulator:\n  ros__parameters:\n    robot:\n      max_vel: 1.0\n")
        proc, _, _ = self.run_world(world("reachable"), "--params", typo)
        self.assertEqual(proc.returncode, 1)
        self.assertIn("robot.max_vel", proc.stderr)

    def test_realtime_runs_against_the_clock_over_dds(self):
        lease = DomainLease()
        try:
            proc, r, _ = self.run_world(world("reachable"), "--realtime", env=lease.env)
        finally:
            lease.release()
        self.assertEqual(proc.returncode, 0, proc.stderr)
        self.assertEqual(r["mode"], "realtime")
        self.assertEqual(r["outcome"], "succeeded")
        # Real time: the wall clock ran at least as long as the sim clock, less a step.
        self.assertGreater(r["wall_time_s"], r["sim_time_s"] - 0.1)

    def test_a_suite_writes_the_summary(self):
        out = os.path.join(self.tmp.name, "suite")
        pattern = os.path.join(WORLDS, "[fhru]*.yaml")  # far_goal, head_on, reachable, unreachable
        proc = veer(["scenario", "suite", pattern, "--jobs", "2", "--out", out, "--stack",
                     GO_TO_GOAL], self.env, timeout=300)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        self.assertEqual(s["runs"], 4)
        self.assertAlmostEqual(s["success_rate"], 0.25)
        self.assertAlmostEqual(s["collision_rate"], 0.25)
        self.assertAlmostEqual(s["timeout_rate"], 0.25)
        self.assertAlmostEqual(s["abort_rate"], 0.25)
        self.assertIsNone(s["mean_barn_score"])
        self.assertGreater(s["mean_time_s"], 0.0)
        with open(os.path.join(out, "summary.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 1)
        self.assertEqual(rows[0]["runs"], "4")
        with open(os.path.join(out, "runs.csv")) as f:
            runs = list(csv.DictReader(f))
        self.assertEqual(sorted(r["outcome"] for r in runs),
                         ["aborted", "collided", "succeeded", "timed_out"])
        proc = veer(["scenario", "suite", os.path.join(self.tmp.name, "none*.yaml"), "--out", out],
                    self.env)
        self.assertEqual(proc.returncode, 1)
        self.assertIn("no world files", proc.stderr)

    def test_a_suite_over_seeds_aggregates_per_seed_with_intervals(self):
        out = os.path.join(self.tmp.name, "seeds")
        pattern = os.path.join(WORLDS, "[hr]*.yaml")  # head_on (collides), reachable
        proc = veer(["scenario", "suite", pattern, "--jobs", "2", "--out", out, "--stack",
                     GO_TO_GOAL, "--seeds", "0-1,4"], self.env, timeout=300)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        self.assertEqual(s["seeds"], [0, 1, 4])
        self.assertEqual(s["runs"], 6)
        self.assertAlmostEqual(s["success_rate"], 0.5)
        self.assertAlmostEqual(s["collision_rate"], 0.5)
        # The Wilson interval of 3 in 6 at 95 %.
        self.assertAlmostEqual(s["success_rate_95"][0], 0.1876, places=3)
        self.assertAlmostEqual(s["success_rate_95"][1], 0.8124, places=3)
        self.assertEqual(sorted(s["per_seed"].keys()), ["0", "1", "4"])
        for seed in ("0", "1", "4"):
            self.assertEqual(s["per_seed"][seed]["runs"], 2)
            self.assertEqual(s["per_seed"][seed]["succeeded"], 1)
        # Each run in its seed's folder, run with that seed.
        with open(os.path.join(out, "seed_4", "reachable", "result.json")) as f:
            self.assertEqual(json.load(f)["seed"], 4)
        # The head-on mover ran into the robot: the collision says with what and how.
        head_on = [r for r in s["results"] if "head_on" in r["world"]]
        self.assertTrue(all(r["collision"]["with"] == "moving" for r in head_on))
        for bad, why in (("3-1", "runs backwards"), ("x", "not a non-negative whole number"),
                         ("2-y", "not a non-negative whole number")):
            proc = veer(["scenario", "suite", pattern, "--out", out, "--seeds", bad], self.env)
            self.assertNotEqual(proc.returncode, 0)
            self.assertIn(why, proc.stderr)


class NavigationStackTest(ScenarioBase):
    """The whole stack (costmaps, planner, DWA) on the paper's worlds, in lockstep."""

    def paper_case(self, case):
        world_file = os.path.join(PAPER, "paper_case%d.yaml" % case)
        if not os.path.exists(world_file):
            self.skipTest("no shared scenarios at " + PAPER)
        params = [os.path.join(REPO, "params", "robot_paper.yaml"),
                  os.path.join(REPO, "params", "paper_case%d.yaml" % case)]
        return self.run_world(world_file, "--stack", NAV, "--params", *params, timeout=300)

    def test_paper_case_1_static_obstacles_succeeds(self):
        proc, r, out = self.paper_case(1)
        self.assertEqual(r["outcome"], "succeeded", proc.stderr[-2000:])
        self.assertEqual(r["collisions"], 0)
        rows = self.read_trajectory(out)
        # It goes round the obstacles: off the straight line by more than half a metre.
        self.assertGreater(max(abs(float(row["y"]) - 3.0) for row in rows), 0.5)
        self.assertLessEqual(r["max_speed_mps"], 0.6 + 1e-9)
        # The paper's shape: top speed (0.6 m/s) within about 2.5 s, then down to the goal.
        speeds = [(float(row["t"]), float(row["v"])) for row in rows]
        self.assertTrue(any(v >= 0.59 for t, v in speeds if t <= 3.0), "no top speed by 3 s")
        self.assertLess(speeds[-1][1], 0.3, "it slows for the goal")

    def test_paper_case_2_oncoming_box_succeeds(self):
        # Table 1's case 2 weights and the controller's moving-obstacle prediction
        # (params/paper_case2.yaml); plain DWA collides here (docs/results.md).
        proc, r, out = self.paper_case(2)
        self.assertEqual(r["outcome"], "succeeded", proc.stderr[-2000:])
        self.assertEqual(r["collisions"], 0)
        rows = self.read_trajectory(out)
        speeds = [float(row["v"]) for row in rows]
        # Near top speed much of the time (0.5 m/s or more for 51 % of the run, measured);
        # it slows near the box (below 0.45 m/s) and recovers.
        self.assertGreater(sum(v >= 0.5 for v in speeds), 0.45 * len(speeds))
        i_slow = next(i for i, v in enumerate(speeds) if i > 60 and v < 0.45)
        self.assertTrue(any(v >= 0.55 for v in speeds[i_slow:]), "it does not recover")
        # It stepped aside for the box: off the line y = 3 by more than the box's half width.
        self.assertGreater(max(abs(float(row["y"]) - 3.0) for row in rows), 0.25)

    def test_the_oracle_run_drives_the_prediction_with_the_true_futures(self):
        # moving_07: a disc comes out from behind a post onto the robot's line. In the oracle
        # run (--oracle) the controller takes the simulator's true movers and their future
        # paths on sim/moving_obstacles instead of its tracker's, reaches the goal, and says
        # in result.json that it was an oracle run.
        proc, r, _ = self.run_world(os.path.join(HERE, "moving", "moving_07.yaml"), "--stack", NAV,
                                    "--oracle", timeout=300)
        self.assertEqual(r["outcome"], "succeeded", proc.stderr[-2000:])
        self.assertEqual(r["collisions"], 0)
        self.assertTrue(r["oracle"])
        self.assertNotIn("old: none are predicted", proc.stderr)

    def test_the_defaults_get_through_a_small_set_of_moving_worlds(self):
        # Four solid worlds (movers that keep apart) with the tracker's movers and the defaults
        # alone (the space-time planner, prediction on, movers turning back at the map's
        # walls): two to five discs and boxes crossing the robot's line, in moving_11 a disc
        # turning back at the end of its lane as the robot crosses beside it. Every run
        # reaches its goal without touching anything.
        out = os.path.join(self.tmp.name, "moving_set")
        pattern = os.path.join(HERE, "moving_solid", "moving_1[1678].yaml")
        proc = veer(["scenario", "suite", pattern, "--jobs", "2", "--out", out, "--stack", NAV],
                    self.env, timeout=600)
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
        self.assertEqual(s["runs"], 4)
        for r in s["results"]:
            self.assertEqual(r["outcome"], "succeeded", "%s: %s" % (r["world"], r["reason"]))
            self.assertIsNone(r["collision"], r["world"])
        self.assertEqual(s["collision_rate"], 0.0)
        # The controller's counts are in each result: every cycle, and how often the safety
        # layer after it slowed or stopped the robot.
        run_dir = [r["dir"] for r in s["results"] if r["world"].endswith("moving_11.yaml")][0]
        with open(os.path.join(run_dir, "result.json")) as f:
            r = json.load(f)
        self.assertEqual(r["collisions"], 0)
        self.assertFalse(r["oracle"])
        self.assertGreater(r["controller"]["cycles"], 100)
        for key in ("evading_cycles", "safety_slowed_cycles", "safety_stopped_cycles"):
            self.assertIn(key, r["controller"])

    def test_paper_case_3_static_and_moving_obstacles_succeeds(self):
        proc, r, _ = self.paper_case(3)
        self.assertEqual(r["outcome"], "succeeded", proc.stderr[-2000:])
        self.assertEqual(r["collisions"], 0)

    def test_the_whole_stack_is_deterministic_under_load(self):
        world_file = os.path.join(PAPER, "paper_case3.yaml")
        if not os.path.exists(world_file):
            self.skipTest("no shared scenarios at " + PAPER)
        args = ["--stack", NAV, "--seed", "7"]
        _, idle, idle_out = self.run_world(world_file, *args, out=os.path.join(self.tmp.name, "a"))
        burners = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(3)]
        try:
            _, loaded, loaded_out = self.run_world(world_file, *args, timeout=600,
                                                   out=os.path.join(self.tmp.name, "b"))
        finally:
            for b in burners:
                b.kill()
                b.wait()
        with open(os.path.join(idle_out, "trajectory.csv")) as f, \
                open(os.path.join(loaded_out, "trajectory.csv")) as g:
            self.assertEqual(f.read(), g.read())
        self.assertEqual(idle["outcome"], loaded["outcome"])

    # sha256 of trajectory.csv of paper case 2, seed 5, with the whole stack's defaults: the
    # same bytes on any x86-64 machine (veer scenario runs libm's portable paths, docs/dwa.md).
    # A change of behaviour changes it; then run the test, check the new run, and pin it anew.
    PINNED_CASE2_SEED5 = "a9d058f7c533ca547ab869d2b8a175a0ef010db564a993ef34954c6842f72a67"

    def test_a_trajectory_is_the_same_bytes_on_any_machine(self):
        world_file = os.path.join(PAPER, "paper_case2.yaml")
        if not os.path.exists(world_file):
            self.skipTest("no shared scenarios at " + PAPER)
        params = [os.path.join(REPO, "params", "robot_paper.yaml"),
                  os.path.join(REPO, "params", "paper_case2.yaml")]
        args = ["--stack", NAV, "--seed", "5", "--params"] + params
        _, r, out = self.run_world(world_file, *args, out=os.path.join(self.tmp.name, "a"), timeout=300)
        # Another tunable already set is kept beside the portable paths, and changes nothing.
        env = dict(self.env, GLIBC_TUNABLES="glibc.malloc.perturb=0")
        _, r2, out2 = self.run_world(world_file, *args, out=os.path.join(self.tmp.name, "b"),
                                     env=env, timeout=300)
        digest = []
        for o in (out, out2):
            with open(os.path.join(o, "trajectory.csv"), "rb") as f:
                digest.append(hashlib.sha256(f.read()).hexdigest())
        self.assertEqual(digest[0], digest[1])
        self.assertEqual(r["outcome"], "succeeded")
        self.assertEqual(digest[0], self.PINNED_CASE2_SEED5)

    def test_an_unreachable_goal_is_aborted_by_the_planner(self):
        proc, r, _ = self.run_world(world("unreachable"), "--stack", NAV)
        self.assertEqual(proc.returncode, 3, proc.stderr[-2000:])
        self.assertEqual(r["outcome"], "aborted")
        self.assertIn("no plan", r["reason"])
        # The navigator passed the planner's word on.
        self.assertEqual(r["navigation"]["state"], "aborted")
        self.assertIn("the planner gave up", r["navigation"]["reason"])

    def test_a_goal_inside_an_obstacle_is_refused_at_once(self):
        proc, r, _ = self.run_world(world("goal_in_obstacle"), "--stack", NAV)
        self.assertEqual(proc.returncode, 3, proc.stderr[-2000:])
        self.assertEqual(r["outcome"], "aborted")
        self.assertIn("goal rejected: the goal (4.5, 2) in 'map' is in an obstacle", r["reason"])
        self.assertLess(r["sim_time_s"], 1.0)
        self.assertEqual(r["navigation"]["state"], "rejected")

    def test_a_goal_heading_is_turned_to(self):
        # The world checks the heading (yaw_tolerance 0.3 about +y): the controller must turn
        # in place once there, which a goal without a heading never asks.
        proc, r, out = self.run_world(world("turn_at_goal"), "--stack", NAV)
        self.assertEqual(r["outcome"], "succeeded", proc.stderr[-2000:])
        rows = self.read_trajectory(out)
        self.assertLess(abs(float(rows[-1]["yaw"]) - 1.5708), 0.3)
        self.assertLess(abs(float(rows[-1]["v"])), 0.05, "it turned on the spot")


if __name__ == "__main__":
    unittest.main()

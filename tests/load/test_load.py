"""Load: ten robots in one world and one DDS domain, each with its whole stack, in lockstep;
and a short soak (goal after goal) with the resident memory watched. The 1000-goal soak is a
measurement (docs/benchmarks.md), run with the same command."""
import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "cli"))
from veer_test_support import REPO, DomainLease, veer  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TEN_LANES = os.path.join(HERE, "worlds", "ten_lanes.yaml")
# A BARN world the whole stack drives both ways (goal, then back to the start).
SOAK_WORLD = os.path.join(REPO, "..", "shared", "data", "barn", "barn_000.yaml")


def load(path):
    with open(path) as f:
        return json.load(f)


class TenRobots(unittest.TestCase):
    """One `veer scenario run --dds`: a participant per robot stack, samples over UDPv4."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="veer-load-")
        cls.lease = DomainLease()
        cls.out = os.path.join(cls.tmp.name, "ten")
        cls.proc = veer(["scenario", "run", TEN_LANES, "--dds", "--no-report", "--out", cls.out],
                        cls.lease.env, timeout=400)
        path = os.path.join(cls.out, "result.json")
        cls.result = load(path) if os.path.exists(path) else None

    @classmethod
    def tearDownClass(cls):
        cls.lease.release()
        cls.tmp.cleanup()

    def setUp(self):
        self.assertIsNotNone(self.result, self.proc.stderr[-3000:])

    def test_every_robot_reaches_its_goal(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr[-3000:])
        self.assertEqual(self.result["outcome"], "succeeded")
        self.assertEqual(self.result["succeeded"], 10)
        names = [r["name"] for r in self.result["robots"]]
        self.assertEqual(names, ["robot%d" % i for i in range(1, 11)])
        for r in self.result["robots"]:
            robot = load(os.path.join(self.out, r["name"], "result.json"))
            self.assertEqual(robot["outcome"], "succeeded", robot["reason"])
            self.assertEqual(robot["namespace"], "/" + r["name"])
            self.assertEqual(robot["collisions"], 0)
            self.assertGreater(robot["path_length_m"], 3.0)
            self.assertIsNotNone(robot["navigation"])
            # Fake localization: the estimate came from the robot's own tf tree (the latest
            # transform, at most one odometry period old: a few millimetres at 0.6 m/s).
            self.assertEqual(robot["estimated_pose"], "tf map -> base_link")
            self.assertLess(robot["localization_max_m"], 0.05)

    def test_neighbours_see_each_other(self):
        # Passing neighbours come within 1.5 m less the footprints, and no nearer than a few
        # decimetres: each sees the other (laser) and keeps off it.
        for r in self.result["robots"]:
            self.assertLess(r["min_clearance_m"], 1.3, r["name"])
            self.assertGreater(r["min_clearance_m"], 0.2, r["name"])

    def test_no_reliable_sample_is_lost(self):
        self.assertEqual(self.result["transport"],
                         "dds (one participant per robot, UDPv4 loopback)")
        topics = {t["topic"]: t for t in self.result["delivery"]}
        for i in range(1, 11):
            for name in ["cmd_vel", "odom", "tf", "scan", "goal_pose", "navigation/status"]:
                topic = "/robot%d/%s" % (i, name)
                self.assertIn(topic, topics)
                self.assertGreater(topics[topic]["written"], 0, topic)
        self.assertTrue(topics["/robot1/cmd_vel"]["reliable"])
        self.assertFalse(topics["/robot1/scan"]["reliable"])
        for t in topics.values():
            if t["reliable"]:
                self.assertEqual(t["written"], t["taken"], t)
                self.assertEqual(t["failed_writes"], 0, t)
        self.assertEqual(self.result["lost_reliable_samples"], 0)
        self.assertEqual(self.result["barrier_timeouts"], 0)

    def test_cpu_and_memory_are_reported(self):
        res = self.result["resources"]
        for key in ["run_cpu_s", "simulator_cpu_s", "stacks_cpu_s", "cpu_s_per_robot",
                    "rss_kb_loaded", "rss_kb_end", "hwm_kb_end", "rss_kb_per_robot_loaded"]:
            self.assertGreater(res[key], 0, key)
        self.assertGreaterEqual(res["hwm_kb_end"], res["rss_kb_end"])
        for r in self.result["robots"]:
            self.assertGreater(r["cpu_s"], 0.0, r["name"])
            self.assertGreater(r["load_rss_kb"], 0, r["name"])


class FleetWorldErrors(unittest.TestCase):
    def test_a_bad_fleet_world_names_file_line_and_key(self):
        with tempfile.TemporaryDirectory(prefix="veer-load-") as tmp:
            path = os.path.join(tmp, "bad.yaml")
            with open(path, "w") as f:
                f.write("name: bad\nrobots:\n"
                        "  - {name: a, start: {x: 1, y: 1, yaw: 0}, goal: {x: 2, y: 2}}\n"
                        "  - {name: a, start: {x: 3, y: 1, yaw: 0}, goal: {x: 4, y: 2}}\n")
            proc = veer(["scenario", "run", path, "--out", tmp], dict(os.environ))
            self.assertEqual(proc.returncode, 1)
            self.assertIn("bad.yaml:4: 'robots[1].name': the name 'a' is taken by robots[0]",
                          proc.stderr)
            proc = veer(["scenario", "soak", path, "--out", tmp], dict(os.environ))
            self.assertEqual(proc.returncode, 1)
            self.assertIn("bad.yaml:4:", proc.stderr)

    def test_a_fleet_runs_in_lockstep_only(self):
        proc = veer(["scenario", "run", TEN_LANES, "--realtime", "--no-report", "--out",
                     tempfile.gettempdir()], dict(os.environ))
        self.assertEqual(proc.returncode, 1)
        self.assertIn("runs in lockstep only", proc.stderr)


class Soak(unittest.TestCase):
    """`veer scenario soak` for 20 goals: the properties of the 1000-goal run."""

    def test_twenty_goals_and_no_growth(self):
        # Like the other tests on the shared data: a clone without ../shared beside it skips.
        if not os.path.exists(SOAK_WORLD):
            self.skipTest("no shared BARN data at " + SOAK_WORLD)
        with tempfile.TemporaryDirectory(prefix="veer-soak-") as tmp:
            env = dict(os.environ)
            env.pop("ROS_DOMAIN_ID", None)
            proc = veer(["scenario", "soak", SOAK_WORLD, "--goals", "20", "--sample-every", "5",
                         "--warmup", "5", "--out", tmp], env, timeout=400)
            self.assertEqual(proc.returncode, 0, proc.stderr[-3000:])
            soak = load(os.path.join(tmp, "soak.json"))
        self.assertTrue(soak["finished"])
        self.assertEqual(soak["goals_run"], 20)
        self.assertEqual(sum(soak["outcomes"].values()), 20)
        self.assertEqual(soak["goals_succeeded"], soak["outcomes"].get("succeeded"))
        self.assertEqual(soak["collisions"], soak["outcomes"].get("collided", 0))
        # The BARN stack reaches every goal of the 1000-goal run (docs/benchmarks.md); a
        # little slack for a machine on which one goal in the twenty turns out otherwise.
        self.assertGreaterEqual(soak["goals_succeeded"], 18, soak["outcomes"])
        self.assertEqual(soak["collisions"], 0, soak["outcomes"])
        self.assertEqual([m["goal"] for m in soak["memory"]], [0, 5, 10, 15, 20])
        # The goals alternate between the world's goal and its start: after a success the
        # next goal is the other end; after a collision the robot is back at the start.
        goals = soak["goals"]
        for prev, cur in zip(goals, goals[1:]):
            if prev["outcome"] == "succeeded":
                self.assertNotEqual((prev["x"], prev["y"]), (cur["x"], cur["y"]))
            elif prev["outcome"] == "collided":
                self.assertEqual((cur["x"], cur["y"]), (goals[0]["x"], goals[0]["y"]))
        for m in soak["memory"]:
            self.assertGreater(m["vmrss_kb"], 0)
            self.assertGreaterEqual(m["vmhwm_kb"], m["vmrss_kb"])
        self.assertTrue(soak["memory_ok"])
        self.assertLessEqual(soak["rss_growth_mib"], soak["rss_tolerance_mib"])

    def test_bad_options_are_refused(self):
        proc = veer(["scenario", "soak", SOAK_WORLD, "--goals", "10", "--warmup", "10"],
                    dict(os.environ))
        self.assertEqual(proc.returncode, 1)
        self.assertIn("--warmup", proc.stderr)
        proc = veer(["scenario", "soak", TEN_LANES, "--goals", "2", "--warmup", "0"],
                    dict(os.environ))
        self.assertEqual(proc.returncode, 1)
        self.assertIn("a soak drives one robot", proc.stderr)


if __name__ == "__main__":
    unittest.main()

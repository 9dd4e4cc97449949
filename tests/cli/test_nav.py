"""veer nav against the whole stack, launched in real time: refused goals say why and leave
the robot be, a goal with a heading is reached and turned to, a cancel stops a goal."""
import os
import subprocess
import tempfile
import unittest

from veer_test_support import REPO, DomainLease, veer, wait_for

WORLD = os.path.join(REPO, "tests", "cli", "worlds", "nav_room.yaml")
LAUNCH = os.path.join(REPO, "launch-scripts", "scenario_nav.launch.yaml")


class VeerNavTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.domain = DomainLease()
        cls.env = cls.domain.env
        cls.log = tempfile.NamedTemporaryFile("w+", prefix="veer_nav_", suffix=".log")
        # Output to a file: a pipe nobody reads would fill and block the stack.
        cls.stack = subprocess.Popen(["veer", "launch", LAUNCH, "world:=" + WORLD],
                                     env=cls.env, stdout=cls.log, stderr=subprocess.STDOUT)

    @classmethod
    def tearDownClass(cls):
        if cls.stack.poll() is None:
            cls.stack.send_signal(2)
            try:
                cls.stack.wait(timeout=30)
            except subprocess.TimeoutExpired:
                cls.stack.kill()
                cls.stack.wait()
        cls.log.close()
        cls.domain.release()

    def stack_log(self):
        self.log.flush()
        with open(self.log.name) as f:
            return f.read()[-4000:]

    def goto(self, *args, timeout=90):
        return veer(["nav", "goto", *args, "--discovery-timeout", "20"], self.env,
                    timeout=timeout + 30)

    def test_1_refused_goals_say_why(self):
        # The stack takes a while to come up: the first answer may need retries.
        results = []

        def answered():
            r = self.goto("20", "20", "--timeout", "15")
            results.append(r)
            return r.returncode == 3 and "rejected" in r.stdout

        self.assertTrue(wait_for(answered, timeout=120, period=1.0),
                        (results[-1].stdout + results[-1].stderr if results else "") +
                        self.stack_log())
        self.assertIn("outside the global costmap", results[-1].stdout)
        r = self.goto("4.5", "3.0", "--timeout", "15")
        self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
        self.assertIn("is in an obstacle", r.stdout)
        r = self.goto("2", "2", "--frame", "no_such_frame", "--timeout", "15")
        self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
        self.assertIn("'no_such_frame' has no transform", r.stdout)
        # Bad input on the command line never reaches the navigator.
        r = veer(["nav", "goto", "1.0"], self.env)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("pose", r.stderr)
        r = veer(["nav", "goto", "nan", "1.0"], self.env)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("finite", r.stderr)

    def test_2_a_goal_with_a_heading_is_reached_and_turned_to(self):
        r = self.goto("3.0", "1.5", "1.5708", "--timeout", "90")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr + self.stack_log())
        # PLANNING may be over before discovery completes both ways; CONTROLLING lasts.
        self.assertIn("controlling", r.stdout)
        self.assertIn("succeeded", r.stdout)
        status = veer(["nav", "status", "--timeout", "5"], self.env)
        self.assertEqual(status.returncode, 0, status.stderr)
        self.assertIn("state: succeeded", status.stdout)
        self.assertIn("goal: [3, 1.5] in 'map'", status.stdout)

    def test_3_cancel_stops_a_goal(self):
        sent = self.goto("1.0", "1.0", "--no-wait")
        self.assertEqual(sent.returncode, 0, sent.stdout + sent.stderr)
        c = veer(["nav", "cancel"], self.env)
        self.assertEqual(c.returncode, 0, c.stderr)
        self.assertTrue(wait_for(lambda: "state: stopped" in veer(
            ["nav", "status", "--timeout", "3"], self.env).stdout, timeout=30), self.stack_log())

    def test_4_map_save_writes_the_map_server_files(self):
        with tempfile.TemporaryDirectory() as d:
            base = os.path.join(d, "room")
            r = veer(["map", "save", base, "--timeout", "20"], self.env)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(base + ".yaml") as f:
                text = f.read()
            for key in ("image:", "resolution:", "origin:", "negate:", "occupied_thresh:",
                        "free_thresh:", "mode:"):
                self.assertIn(key, text)
            with open(base + ".pgm", "rb") as f:
                header = f.read(2)
            self.assertEqual(header, b"P5")
            # The simulator's map of the room: 6 m x 4 m at 0.05 m.
            self.assertIn("120 x 80 cells", r.stdout)
        missing = veer(["map", "save", os.path.join(d, "x"), "--topic", "/no_map",
                        "--timeout", "1"], self.env)
        self.assertEqual(missing.returncode, 1)
        self.assertIn("no map on /no_map", missing.stderr)


if __name__ == "__main__":
    unittest.main()

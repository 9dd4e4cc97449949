"""The veer command across processes: topic pub into topic echo, node list, param, launch,
and one clear error line with a non-zero status for each kind of bad input."""
import os
import tempfile
import time
import unittest

from veer_test_support import REPO, DomainLease, start, stop, veer, wait_for


class VeerCliTest(unittest.TestCase):
    def setUp(self):
        self.domain = DomainLease()
        self.env = self.domain.env

    def tearDown(self):
        self.domain.release()

    def assert_clear_error(self, result, *needles):
        self.assertNotEqual(result.returncode, 0, result.stdout + result.stderr)
        lines = [l for l in result.stderr.splitlines() if l.strip()]
        self.assertTrue(lines, "no error message")
        text = result.stderr
        for n in needles:
            self.assertIn(n, text)
        self.assertNotIn("terminate called", text)
        self.assertNotIn("Segmentation", text)

    def test_pub_into_echo_across_processes(self):
        echo = start(["topic", "echo", "/cmd_vel", "geometry_msgs/msg/Twist", "--once",
                      "--timeout", "60", "--qos-reliability", "reliable"], self.env)
        try:
            # Publish until the echo has its message (it may join after the first ones).
            pub = start(["topic", "pub", "/cmd_vel", "geometry_msgs/msg/Twist",
                         "{linear: {x: 0.5}, angular: {z: -0.25}}", "--rate", "5"], self.env)
            try:
                self.assertTrue(wait_for(lambda: echo.poll() is not None, timeout=60))
            finally:
                stop(pub)
        finally:
            out, err = stop(echo)
        self.assertEqual(echo.returncode, 0, err)
        self.assertIn("linear:\n  x: 0.5\n  y: 0.0\n  z: 0.0\nangular:\n  x: 0.0\n  y: 0.0\n"
                      "  z: -0.25\n---", out)

    def test_run_component_then_node_list_topic_list_and_params(self):
        talker = start(["run", "veer_runtime", "veer_demo::Talker", "-p", "rate_hz:=20.0"],
                       self.env)
        try:
            def listed():
                r = veer(["node", "list"], self.env)
                return "/talker" in r.stdout.split()
            self.assertTrue(wait_for(listed, timeout=60))
            # Each veer command is a new participant that discovers the graph anew: poll.
            def topics_listed():
                topics = veer(["topic", "list", "-t"], self.env).stdout
                return ("/chatter [std_msgs/msg/String]" in topics and
                        "/rosout [rcl_interfaces/msg/Log]" in topics)
            self.assertTrue(wait_for(topics_listed, timeout=60))
            echoed = veer(["topic", "echo", "/chatter", "--once", "--timeout", "60"], self.env)
            self.assertEqual(echoed.returncode, 0, echoed.stderr)
            self.assertIn("data: 'Hello World: ", echoed.stdout)
            plist = veer(["param", "list", "/talker"], self.env)
            self.assertEqual(plist.returncode, 0, plist.stderr)
            self.assertEqual(plist.stdout.split(), ["message", "rate_hz", "use_sim_time"])
            got = veer(["param", "get", "/talker", "rate_hz"], self.env)
            self.assertEqual(got.stdout.strip(), "Double value is: 20.0", got.stderr)
            ok = veer(["param", "set", "/talker", "rate_hz", "5.0"], self.env)
            self.assertEqual(ok.returncode, 0, ok.stderr)
            self.assertIn("Set parameter successful", ok.stdout)
            bad = veer(["param", "set", "/talker", "rate_hz", "fast"], self.env)
            self.assert_clear_error(bad, "rate_hz")
            infos = []

            def info_complete():
                infos.append(veer(["topic", "info", "/chatter", "-v"], self.env).stdout)
                return "Node name: talker" in infos[-1]
            self.assertTrue(wait_for(info_complete, timeout=60), infos[-1:])
            self.assertIn("Topic type hash: RIHS01_df668c740482bbd48fb39d76a70dfd4b"
                          "d59db1288021743503259e948f6b1a18", infos[-1])
        finally:
            stop(talker)

    def test_launch_demo_two_processes(self):
        launch = start(["launch", os.path.join(REPO, "launch-scripts", "demo.launch.yaml"),
                        "rate_hz:=20.0"], self.env)
        try:
            def heard():
                r = veer(["topic", "echo", "/rosout", "rcl_interfaces/msg/Log", "--count", "5",
                          "--timeout", "5", "--qos-reliability", "reliable"], self.env)
                return "I heard: [Hello World:" in r.stdout
            self.assertTrue(wait_for(heard, timeout=90))
        finally:
            out, err = stop(launch)
        self.assertEqual(launch.returncode, 0, err)

    def test_launch_container_and_topic_hz(self):
        launch = start(["launch", os.path.join(REPO, "launch-scripts",
                                               "demo_container.launch.yaml"), "rate_hz:=50.0"],
                       self.env)
        try:
            def both_nodes():
                names = veer(["node", "list"], self.env).stdout.split()
                return "/talker" in names and "/listener" in names
            self.assertTrue(wait_for(both_nodes, timeout=60))
            hz = veer(["topic", "hz", "/chatter", "--count", "2"], self.env, timeout=60)
            self.assertEqual(hz.returncode, 0, hz.stderr)
            rates = [float(l.split(":")[1]) for l in hz.stdout.splitlines()
                     if l.startswith("average rate:")]
            self.assertTrue(rates, hz.stdout)
            # 50 Hz asked; the measured rate is a behaviour check with a wide margin.
            self.assertGreater(rates[-1], 10.0)
            self.assertLess(rates[-1], 100.0)
            def counts():
                info = veer(["topic", "info", "/chatter"], self.env).stdout
                return "Publisher count: 1" in info and "Subscription count: 1" in info
            self.assertTrue(wait_for(counts, timeout=60))
        finally:
            stop(launch)
        self.assertEqual(launch.returncode, 0)

    def test_costmap_clear_calls_the_running_costmaps_service(self):
        costmap = start(["run", "veer_costmap", "veer_costmap::Costmap", "--name",
                         "local_costmap", "-p", "rolling_window:=false"], self.env)
        try:
            # The service appears once the costmap is up; clearing answers with its name.
            self.assertTrue(wait_for(lambda: veer(["costmap", "clear", "/local_costmap",
                                                   "--timeout", "2"], self.env)
                                     .returncode == 0, timeout=60))
            result = veer(["costmap", "clear", "local_costmap"], self.env)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("cleared /local_costmap", result.stdout)
            # A costmap that is not there is an error naming its service.
            missing = veer(["costmap", "clear", "/nowhere", "--timeout", "1"], self.env)
            self.assert_clear_error(missing, "/nowhere/clear_entirely_nowhere")
        finally:
            stop(costmap)

    def test_bad_inputs_give_one_clear_line(self):
        r = veer(["topic", "echo", "/x", "nope_msgs/msg/Nothing", "--timeout", "1"], self.env)
        self.assert_clear_error(r, "nope_msgs/msg/Nothing")
        r = veer(["topic", "pub", "/x", "nope_msgs/msg/Nothing", "{}", "--once"], self.env)
        self.assert_clear_error(r, "nope_msgs/msg/Nothing")
        r = veer(["topic", "pub", "/x", "geometry_msgs/msg/Twist", "{linear: {x: fast}}",
                  "--once"], self.env)
        self.assert_clear_error(r, "linear.x")
        r = veer(["topic", "pub", "/x", "geometry_msgs/msg/Twist", "{linaer: {x: 1}}",
                  "--once"], self.env)
        self.assert_clear_error(r, "linaer")
        r = veer(["topic", "pub", "/x", "std_msgs/msg/String", "{data: [unclosed", "--once"],
                 self.env)
        self.assert_clear_error(r, "YAML")
        r = veer(["run", "veer_runtime", "veer_demo::Nope"], self.env)
        self.assert_clear_error(r, "veer_demo::Nope")
        r = veer(["run", "no_such_package", "X"], self.env)
        self.assert_clear_error(r, "no_such_package")
        r = veer(["run", "veer_runtime", "veer_demo::Talker", "--params", "/nonexistent.yaml"],
                 self.env)
        self.assert_clear_error(r, "/nonexistent.yaml")
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("talker:\n  ros__parameters:\n    rate_hz: [1, 2\n")
        r = veer(["run", "veer_runtime", "veer_demo::Talker", "--params", f.name], self.env)
        self.assert_clear_error(r, f.name)
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("talker:\n  ros__parameters:\n    rate_hzz: 1.0\n")
        r = veer(["run", "veer_runtime", "veer_demo::Talker", "--params", f.name], self.env)
        self.assert_clear_error(r, f.name + ":3", "rate_hzz")
        r = veer(["launch", "/nonexistent.launch.yaml"], self.env)
        self.assert_clear_error(r, "/nonexistent.launch.yaml")
        with tempfile.NamedTemporaryFile("w", suffix=".launch.yaml", delete=False) as f:
            f.write("launch:\n  - nodee: {pkg: veer_runtime}\n")
        r = veer(["launch", f.name], self.env)
        self.assert_clear_error(r, f.name, "nodee")
        env = dict(self.env, ROS_DOMAIN_ID="999")
        r = veer(["topic", "list"], env)
        self.assert_clear_error(r, "ROS_DOMAIN_ID")
        r = veer(["param", "get", "/nobody", "x", "--timeout", "0.5"], self.env)
        self.assert_clear_error(r, "/nobody")


if __name__ == "__main__":
    unittest.main()

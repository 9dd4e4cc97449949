"""The stack split over two hosts: network namespaces joined by veth (needs root and ip netns).

Host A (robot): simulator, local costmap, DWA controller (launch/host_robot.launch.yaml).
Host B (planning): global costmap, planner, navigator (launch/host_planning.launch.yaml).
Everything between them goes over the veth link: /map, /scan, /odom and tf to B; the plan and
the navigator's status to A.

1. Multicast discovery over a direct veth pair: the paper case 1 goal is reached; host B is
   killed mid-run (SIGKILL, no goodbye) and the robot stops, because the controller's inputs
   from B (the navigator's status) go stale; B comes back, the goal is sent again, the run
   ends at the goal.
2. A discovery server in a third namespace, multicast off on every link: the goal is reached.
"""
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import yaml

import interop_support as s

GOAL_YAML = "{header: {frame_id: map}, pose: {position: {x: 9.0, y: 3.0}, orientation: {w: 1.0}}}"


def netns_unavailable():
    if os.geteuid() != 0:
        return "needs root for ip netns (run the tests as root)"
    if not shutil.which("ip"):
        return "needs iproute2 (ip)"
    name = "veerchk%d" % os.getpid()
    r = subprocess.run(["ip", "netns", "add", name], capture_output=True, text=True)
    if r.returncode != 0:
        return "ip netns is not permitted here: " + r.stderr.strip()
    subprocess.run(["ip", "netns", "del", name], capture_output=True)
    return None


def sh(*argv):
    r = subprocess.run(list(argv), capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("%s: %s" % (" ".join(argv), r.stderr.strip()))
    return r.stdout


class Messages:
    """The YAML messages (separated by ---) that `veer topic echo` prints, as dicts."""

    def __init__(self, proc):
        self.proc, self.i, self.buf, self.msgs, self.cursor = proc, 0, [], [], 0

    def _pump(self):
        lines = self.proc.lines
        while self.i < len(lines):
            line = lines[self.i]
            self.i += 1
            if line.strip() == "---":
                try:
                    self.msgs.append(yaml.safe_load("".join(self.buf)))
                except yaml.YAMLError:
                    pass
                self.buf = []
            else:
                self.buf.append(line)

    def wait_for(self, predicate, timeout):
        """The first message not yet looked at that satisfies predicate, or None."""
        deadline = time.monotonic() + timeout
        while True:
            self._pump()
            while self.cursor < len(self.msgs):
                m = self.msgs[self.cursor]
                self.cursor += 1
                try:
                    if predicate(m):
                        return m
                except (KeyError, TypeError):
                    pass
            if time.monotonic() >= deadline or not self.proc.alive():
                return None
            time.sleep(0.05)

    def all(self):
        self._pump()
        return list(self.msgs)


def speed(odom):
    return abs(odom["twist"]["twist"]["linear"]["x"]) + abs(odom["twist"]["twist"]["angular"]["z"])


@unittest.skipIf(netns_unavailable(), netns_unavailable() or "")
class SeveralHosts(unittest.TestCase):
    def setUp(self):
        self.lease = s.DomainLease()
        self.addCleanup(self.lease.release)
        tag = "%d%d" % (self.lease.id, os.getpid() % 1000)
        self.ns = {h: "veer%s_%s" % (h, tag) for h in ("A", "B", "C")}
        self.tmp = tempfile.mkdtemp(prefix="veer-hosts-")
        self.addCleanup(shutil.rmtree, self.tmp, True)
        self.world = s.world_copy(self.tmp)
        self.env = dict(os.environ, ROS_DOMAIN_ID=str(self.lease.id))
        for k in ("ROS_AUTOMATIC_DISCOVERY_RANGE", "ROS_STATIC_PEERS", "ROS_LOCALHOST_ONLY",
                  "ROS_DISCOVERY_SERVER"):
            self.env.pop(k, None)
        self.procs = []
        self.addCleanup(self.teardown_network)
        self.addCleanup(self.stop_all)

    # ------------------------------------------------------------------ network

    def add_ns(self, h):
        sh("ip", "netns", "add", self.ns[h])
        sh("ip", "-n", self.ns[h], "link", "set", "lo", "up")

    def teardown_network(self):
        for name in self.ns.values():
            subprocess.run(["ip", "netns", "del", name], capture_output=True)

    def veth(self, a, b, a_addr=None, b_addr=None, a_if="eth0", b_if="eth0"):
        """A veth pair between namespaces a and b, with addresses (/24) where given."""
        tmp_a, tmp_b = "va%d" % os.getpid(), "vb%d" % os.getpid()
        sh("ip", "link", "add", tmp_a, "type", "veth", "peer", "name", tmp_b)
        sh("ip", "link", "set", tmp_a, "netns", self.ns[a])
        sh("ip", "link", "set", tmp_b, "netns", self.ns[b])
        sh("ip", "-n", self.ns[a], "link", "set", tmp_a, "name", a_if)
        sh("ip", "-n", self.ns[b], "link", "set", tmp_b, "name", b_if)
        for h, ifname, addr in ((a, a_if, a_addr), (b, b_if, b_addr)):
            if addr:
                sh("ip", "-n", self.ns[h], "addr", "add", addr + "/24", "dev", ifname)
            sh("ip", "-n", self.ns[h], "link", "set", ifname, "up")

    # ------------------------------------------------------------------ processes

    def start(self, host, argv, env=None):
        p = s.Proc(["ip", "netns", "exec", self.ns[host]] + argv, env or self.env,
                   name="%s: %s" % (host, " ".join(argv[:3])))
        self.procs.append(p)
        return p

    def stop_all(self):
        for p in self.procs:
            p.stop()

    def launch_robot(self, env=None):
        return self.start("A", ["veer", "launch", os.path.join(s.LAUNCH_DIR, "host_robot.launch.yaml"),
                                "world:=" + self.world], env)

    def launch_planning(self, env=None):
        return self.start("B", ["veer", "launch",
                                os.path.join(s.LAUNCH_DIR, "host_planning.launch.yaml")], env)

    def watch(self, host, topic, type_, env=None, durable=False):
        argv = ["veer", "topic", "echo", topic, type_, "--no-arr", "--timeout", "300"]
        if durable:
            argv += ["--qos-durability", "transient_local", "--qos-reliability", "reliable"]
        return Messages(self.start(host, argv, env))

    def send_goal(self, env=None):
        """Publishes the world's goal on host A once the navigator (host B) is matched."""
        r = s.run(["ip", "netns", "exec", self.ns["A"], "veer", "topic", "pub", "/goal_pose",
                   "geometry_msgs/msg/PoseStamped", GOAL_YAML, "--once", "-w", "1",
                   "--max-wait-time-secs", "90"], env or self.env, timeout=150)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("no subscription matched", r.stderr)

    def wait_ready(self, host, env=None):
        """The planning host has the map from the robot's host: its global costmap is out."""
        p = self.watch(host, "/global_costmap/costmap", "nav_msgs/msg/OccupancyGrid", env,
                       durable=True)
        self.assertIsNotNone(p.wait_for(lambda m: m["header"]["frame_id"] == "map", 120),
                             "no global costmap on host " + host + ":\n" + self.dump())
        p.proc.stop()

    def dump(self):
        return "\n".join("---- %s\n%s" % (p.name, p.output()[-2500:]) for p in self.procs)

    def run_to_goal(self, status, timeout=240):
        m = status.wait_for(lambda m: m["outcome"] != 0, timeout)
        self.assertIsNotNone(m, "the run did not end:\n" + self.dump())
        self.assertEqual(m["outcome"], 1, "not succeeded: %s\n%s" % (m, self.dump()))

    # ------------------------------------------------------------------ tests

    def test_two_hosts_multicast_and_a_host_that_disappears(self):
        self.add_ns("A")
        self.add_ns("B")
        self.veth("A", "B", "10.77.0.1", "10.77.0.2")
        for h in ("A", "B"):  # multicast discovery (SUBNET) needs a route for 239.255.0.1
            sh("ip", "-n", self.ns[h], "route", "add", "224.0.0.0/4", "dev", "eth0")
        robot = self.launch_robot()
        planning = self.launch_planning()
        self.wait_ready("B")
        status = self.watch("A", "/sim/status", "veer_msgs/msg/SimulationStatus", durable=True)
        odom = self.watch("A", "/odom", "nav_msgs/msg/Odometry")
        self.send_goal()
        # Under way, with some distance still to go.
        m = status.wait_for(lambda m: m["outcome"] == 0 and m["distance_to_goal"] < 6.5, 120)
        self.assertIsNotNone(m, "the robot did not get going:\n" + self.dump())
        self.assertIsNotNone(odom.wait_for(lambda m: speed(m) > 0.2, 60), self.dump())

        # Host B disappears: its processes are killed, nothing is said on the wire.
        planning.kill(signal.SIGKILL)
        planning.p.wait(timeout=30)
        killed_at = time.monotonic()
        odom.wait_for(lambda m: False, 0)  # skip what came before the kill
        stopped = odom.wait_for(lambda m: speed(m) < 1e-3, 60)
        self.assertIsNotNone(stopped, "the robot did not stop:\n" + self.dump())
        self.stop_time_s = time.monotonic() - killed_at
        print("robot stopped %.2f s after host B was killed" % self.stop_time_s)
        self.assertTrue(robot.alive(), self.dump())
        self.assertTrue(any("stopping" in l and "navig" in l for l in robot.lines + robot.err_lines),
                        "the controller did not say why it stopped:\n" + self.dump())
        self.assertEqual(status.all()[-1]["outcome"], 0, "the run ended while host B was away")

        # Host B comes back; the goal is sent again (the navigator that had it is gone).
        self.launch_planning()
        self.wait_ready("B")
        self.send_goal()
        self.run_to_goal(status)

    def test_discovery_server_in_a_third_host_multicast_off(self):
        for h in ("A", "B", "C"):
            self.add_ns(h)
        # C is the switch and the server's host: a bridge joins the three.
        sh("ip", "-n", self.ns["C"], "link", "add", "br0", "type", "bridge")
        self.veth("A", "C", "10.78.0.1", None, "eth0", "pa")
        self.veth("B", "C", "10.78.0.2", None, "eth0", "pb")
        for port in ("pa", "pb"):
            sh("ip", "-n", self.ns["C"], "link", "set", port, "master", "br0")
        sh("ip", "-n", self.ns["C"], "addr", "add", "10.78.0.3/24", "dev", "br0")
        sh("ip", "-n", self.ns["C"], "link", "set", "br0", "up")
        for h, ifname in (("A", "eth0"), ("B", "eth0"), ("C", "br0")):
            sh("ip", "-n", self.ns[h], "link", "set", ifname, "multicast", "off")
        argv = s.discovery_server_argv(0, "10.78.0.3", 11811)
        if argv is None:
            self.skipTest("fastdds-tools (fastdds discovery) is not installed")
        server = self.start("C", argv)
        self.assertTrue(s.wait_until(lambda: "Server is running" in server.output(), 30),
                        server.output())
        env = dict(self.env, ROS_DISCOVERY_SERVER="10.78.0.3:11811")
        self.launch_robot(env)
        self.launch_planning(env)
        self.wait_ready("B", env)
        status = self.watch("A", "/sim/status", "veer_msgs/msg/SimulationStatus", env,
                            durable=True)
        self.send_goal(env)
        self.run_to_goal(status)


if __name__ == "__main__":
    unittest.main()

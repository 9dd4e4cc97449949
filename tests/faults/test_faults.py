"""Faults (issue 9): the controller or the localization killed and restarted mid-run, and
clean shutdown.

The stack is split in processes (launch/base.launch.yaml: simulator, global costmap, planner,
navigator; launch/controller.launch.yaml: local costmap and DWA controller; with AMCL,
launch/amcl.launch.yaml), in real time on sim time. Timing is asserted only as "within the
timeout plus generous slack", in sim time read from the messages' stamps.
"""
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cli"))
from veer_test_support import REPO, DomainLease, wait_for  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
WORLD = os.path.join(REPO, "tests", "cli", "worlds", "nav_room.yaml")
BASE = os.path.join(HERE, "launch", "base.launch.yaml")
CONTROLLER = os.path.join(HERE, "launch", "controller.launch.yaml")
AMCL = os.path.join(HERE, "launch", "amcl.launch.yaml")
CONTROLLER_THROWS = os.path.join(HERE, "launch", "controller_throws.launch.yaml")
CMD_TIMEOUT_S = 0.5   # robot.cmd_timeout_s of the simulator (params/robot_paper.yaml)
MAX_V, MAX_DEC_V = 0.6, 0.3
# Braking starts within the cmd_vel timeout and ends v/dec later; slack for a loaded machine.
STOP_WITHIN_S = CMD_TIMEOUT_S + MAX_V / MAX_DEC_V + 2.0
GOAL = ("5.2", "1.2")


def shm_files():
    try:
        return {f for f in os.listdir("/dev/shm") if f.startswith(("fastrtps_", "fast_datasharing"))}
    except FileNotFoundError:
        return set()


class Proc:
    """A process in its own session, its output in a file (a pipe nobody reads would block)."""

    def __init__(self, args, env):
        self.log = tempfile.NamedTemporaryFile("w+", prefix="veer_faults_", suffix=".log")
        self.p = subprocess.Popen(args, env=env, stdout=self.log, stderr=subprocess.STDOUT,
                                  start_new_session=True)

    def text(self):
        self.log.flush()
        with open(self.log.name) as f:
            return f.read()

    def signal_group(self, sig):
        try:
            os.killpg(self.p.pid, sig)
        except ProcessLookupError:
            pass

    def close(self):
        if self.p.poll() is None:
            self.signal_group(signal.SIGINT)
            try:
                self.p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.signal_group(signal.SIGKILL)
                self.p.wait()
        self.signal_group(signal.SIGKILL)  # any child left behind
        self.log.close()


def echo(topic, env):
    return Proc(["veer", "topic", "echo", topic, "--no-arr", "--discovery-timeout", "30"], env)


def odometry(text):
    """(sim time s, forward speed) of each echoed nav_msgs/Odometry."""
    out = []
    for block in text.split("---"):
        t = re.search(r"sec: (\d+)\s+nanosec: (\d+)", block)
        v = re.search(r"linear:\s+x: (\S+)", block)
        if t and v:
            out.append((int(t.group(1)) + int(t.group(2)) * 1e-9, float(v.group(1))))
    return out


def twists(text):
    out = []
    for block in text.split("---"):
        v = re.search(r"linear:\s+x: (\S+)", block)
        w = re.search(r"angular:\s+x: \S+\s+y: \S+\s+z: (\S+)", block)
        if v and w:
            out.append((float(v.group(1)), float(w.group(1))))
    return out


def poses(text):
    """(sim time s, x, y, yaw) of each echoed nav_msgs/Odometry."""
    out = []
    for block in text.split("---"):
        t = re.search(r"sec: (\d+)\s+nanosec: (\d+)", block)
        p = re.search(r"position:\s+x: (\S+)\s+y: (\S+)", block)
        q = re.search(r"orientation:\s+x: \S+\s+y: \S+\s+z: (\S+)\s+w: (\S+)", block)
        if t and p and q:
            out.append((int(t.group(1)) + int(t.group(2)) * 1e-9, float(p.group(1)),
                        float(p.group(2)), 2.0 * math.atan2(float(q.group(1)), float(q.group(2)))))
    return out


def stop_reasons(text):
    """The stop_reason of each echoed veer_msgs/DwaDiagnostics."""
    return [m.strip().strip("'\"") for m in re.findall(r"stop_reason: (.*)", text)]


class ProcessFaults(unittest.TestCase):
    """Processes of one test class, the ground truth echoed; no tests of its own."""

    @classmethod
    def spawn(cls, args):
        p = Proc(args, cls.env)
        cls.procs.append(p)
        return p

    @classmethod
    def tearDownClass(cls):
        for p in reversed(cls.procs):
            p.close()
        cls.domain.release()

    def speeds(self):
        return odometry(self.truth.text())

    def wait_moving(self, timeout=90):
        ok = wait_for(lambda: any(v > 0.3 for _, v in self.speeds()[-5:]), timeout=timeout, period=0.2)
        self.assertTrue(ok, "the robot never drove: " + self.base.text()[-3000:] +
                        self.controller.text()[-3000:])

    def assert_stops_after(self, t_fault, what):
        def stopped():
            s = self.speeds()
            return any(t > t_fault and abs(v) < 1e-3 for t, v in s)
        self.assertTrue(wait_for(stopped, timeout=60, period=0.2), what + ": the robot never stopped")
        t_stop = min(t for t, v in self.speeds() if t > t_fault and abs(v) < 1e-3)
        sys.stderr.write("%s: stopped %.2f s (sim) after the fault\n" % (what, t_stop - t_fault))
        self.assertLessEqual(t_stop - t_fault, STOP_WITHIN_S,
                             "%s: stopped %.2f s (sim) after the fault" % (what, t_stop - t_fault))
        return t_stop


class ControllerProcessFaults(ProcessFaults):
    @classmethod
    def setUpClass(cls):
        cls.domain = DomainLease()
        cls.env = cls.domain.env
        cls.shm_before = shm_files()
        cls.procs = []
        cls.base = cls.spawn(["veer", "launch", BASE, "world:=" + WORLD])
        cls.controller = cls.spawn(["veer", "launch", CONTROLLER])
        cls.truth = cls.spawn(["veer", "topic", "echo", "/sim/ground_truth", "--no-arr",
                               "--discovery-timeout", "30"])

    def test_1_sigkill_of_the_controller_stops_the_robot_and_a_restart_resumes_the_goal(self):
        goto = self.spawn(["veer", "nav", "goto", *GOAL, "--discovery-timeout", "30",
                           "--timeout", "200"])
        self.wait_moving()
        # SIGKILL: no zero command, no goodbye; only the base's cmd_vel timeout stops it.
        self.controller.signal_group(signal.SIGKILL)
        self.controller.p.wait(timeout=10)
        t_kill = self.speeds()[-1][0]
        self.assert_stops_after(t_kill, "after SIGKILL of the controller")
        self.assertIsNone(goto.p.poll(), "the goal ended while the controller was dead: " + goto.text())
        # The same goal, never sent again: the restarted controller takes it from
        # navigation/status, which the navigator keeps publishing.
        type(self).controller = self.spawn(["veer", "launch", CONTROLLER])
        self.assertTrue(wait_for(lambda: goto.p.poll() is not None, timeout=200, period=0.5),
                        "the goal did not end after the restart: " + goto.text())
        self.assertEqual(goto.p.returncode, 0, goto.text() + self.controller.text()[-3000:])
        self.assertIn("succeeded", goto.text())
        self.assertEqual(goto.text().count("goal sent"), 1)
        t_restart_moving = [t for t, v in self.speeds() if t > t_kill and v > 0.1]
        self.assertTrue(t_restart_moving, "the robot never drove again after the restart")

    def test_2_a_throwing_callback_under_exit_ends_the_process_and_the_base_brakes(self):
        # The controller's process with a fault injector whose scan callback throws 8 s after
        # its first scan; VEER_ON_EXCEPTION=exit: the process ends with status 70 at once.
        self.controller.signal_group(signal.SIGINT)
        self.controller.p.wait(timeout=30)
        throwing = Proc(["veer", "launch", CONTROLLER_THROWS], dict(self.env, VEER_ON_EXCEPTION="exit"))
        self.procs.append(throwing)
        goto = self.spawn(["veer", "nav", "goto", "1.0", "1.0", "--discovery-timeout", "30",
                           "--timeout", "200"])
        self.wait_moving()
        self.assertTrue(wait_for(lambda: throwing.p.poll() is not None, timeout=60, period=0.2),
                        "the throwing controller did not exit: " + throwing.text()[-3000:])
        t_exit = self.speeds()[-1][0]
        self.assertEqual(throwing.p.returncode, 70, throwing.text()[-3000:])
        self.assertIn("callback fault in node 'fault_injector': the subscription on '/scan' threw: "
                      "fault 0 injected", throwing.text())
        self.assertIn("FATAL", throwing.text())
        self.assert_stops_after(t_exit, "after the controller's process exited on a callback fault")
        # A supervisor's restart: the goal, sent once, resumes.
        type(self).controller = self.spawn(["veer", "launch", CONTROLLER])
        self.assertTrue(wait_for(lambda: goto.p.poll() is not None, timeout=200, period=0.5),
                        "the goal did not end after the restart: " + goto.text())
        self.assertEqual(goto.p.returncode, 0, goto.text() + self.controller.text()[-3000:])

    def test_3_sigint_and_sigterm_shut_down_cleanly_with_a_zero_command(self):
        goto = self.spawn(["veer", "nav", "goto", "1.5", "2.5", "--discovery-timeout", "30",
                           "--timeout", "200"])
        cmd = self.spawn(["veer", "topic", "echo", "/cmd_vel", "geometry_msgs/msg/Twist"])
        self.wait_moving()
        self.assertTrue(wait_for(lambda: any(v > 0.05 for v, _ in twists(cmd.text())), timeout=30),
                        "no forward command seen on /cmd_vel")
        self.controller.signal_group(signal.SIGINT)
        self.assertEqual(self.controller.p.wait(timeout=30), 0, self.controller.text()[-3000:])
        # The controller's last word on /cmd_vel is a zero command.
        self.assertTrue(wait_for(lambda: twists(cmd.text())[-1] == (0.0, 0.0), timeout=10),
                        "last commands: %s" % twists(cmd.text())[-5:])
        t_int = self.speeds()[-1][0]
        self.assert_stops_after(t_int, "after SIGINT of the controller")
        goto.signal_group(signal.SIGINT)
        cmd.signal_group(signal.SIGINT)
        self.truth.signal_group(signal.SIGINT)
        self.base.signal_group(signal.SIGTERM)
        self.assertEqual(self.base.p.wait(timeout=30), 0, self.base.text()[-3000:])
        for p in (cmd, self.truth):
            p.p.wait(timeout=30)
        # Participants deleted: the processes are gone, and no shared-memory segment of theirs
        # is left (the default transport is UDPv4 only).
        self.assertEqual(shm_files() - self.shm_before, set())
        for p in (self.base, self.controller):
            self.assertNotIn("Segmentation", p.text())
            self.assertNotIn("terminate called", p.text())


class LocalizationProcessFaults(ProcessFaults):
    """AMCL in its own process (base.launch.yaml fake_localization:=false, amcl.launch.yaml,
    controller.launch.yaml): SIGKILL of AMCL mid-run leaves map -> odom to go stale."""

    @classmethod
    def setUpClass(cls):
        cls.domain = DomainLease()
        cls.env = cls.domain.env
        cls.procs = []
        cls.base = cls.spawn(["veer", "launch", BASE, "world:=" + WORLD, "fake_localization:=false"])
        cls.amcl = cls.spawn(["veer", "launch", AMCL, "x:=1.0", "y:=2.0", "yaw:=0.0"])
        cls.controller = cls.spawn(["veer", "launch", CONTROLLER])
        cls.truth = cls.spawn(["veer", "topic", "echo", "/sim/ground_truth", "--no-arr",
                               "--discovery-timeout", "30"])
        cls.diagnostics = cls.spawn(["veer", "topic", "echo", "/dwa/diagnostics", "--no-arr",
                                     "--discovery-timeout", "30"])
        cls.goto = None

    def test_1_sigkill_of_amcl_stops_the_robot_on_the_stale_pose(self):
        type(self).goto = self.spawn(["veer", "nav", "goto", *GOAL, "--discovery-timeout", "30",
                                      "--timeout", "200"])
        self.wait_moving()
        said_before = len(stop_reasons(self.diagnostics.text()))
        self.amcl.signal_group(signal.SIGKILL)
        self.amcl.p.wait(timeout=10)
        t_kill = self.speeds()[-1][0]
        self.assert_stops_after(t_kill, "after SIGKILL of AMCL")
        self.assertTrue(wait_for(lambda: any("is stale" in r for r in
                                             stop_reasons(self.diagnostics.text())[said_before:]),
                                 timeout=30, period=0.2),
                        "the controller never said why it stopped: %s"
                        % stop_reasons(self.diagnostics.text())[said_before:][-5:])

    def test_2_a_restarted_amcl_resumes_the_goal(self):
        self.assertIsNotNone(self.goto, "test_1 sent no goal")
        self.assertIsNone(self.goto.p.poll(), "the goal ended while AMCL was dead: " + self.goto.text())
        # The new AMCL is told where the robot is (RViz's "2D Pose Estimate").
        _, x, y, yaw = poses(self.truth.text())[-1]
        type(self).amcl = self.spawn(["veer", "launch", AMCL, "x:=%.3f" % x, "y:=%.3f" % y,
                                      "yaw:=%.3f" % yaw])
        self.assertTrue(wait_for(lambda: self.goto.p.poll() is not None, timeout=200, period=0.5),
                        "the goal did not end after the restart: " + self.goto.text())
        self.assertEqual(self.goto.p.returncode, 0, self.goto.text() + self.amcl.text()[-3000:])
        self.assertIn("succeeded", self.goto.text())
        self.assertEqual(self.goto.text().count("goal sent"), 1)


if __name__ == "__main__":
    unittest.main()

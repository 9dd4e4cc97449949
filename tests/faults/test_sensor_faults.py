"""Sensor faults on the whole stack (issue 9), in deterministic lockstep.

`veer scenario run` drives tests/faults/worlds/long_hall.yaml with the stack of
tests/fault_injection/launch/scenario_nav_faults.launch.yaml: veer_fault_injection's
FaultInjector sits between the simulator and every consumer of scan, odom and /tf, and drops
or corrupts them on the schedule of each run; the StatusRecorder writes every change of the
DWA controller's stop_reason (dwa/diagnostics) and of navigation/status with its sim time.
For each fault: the controller stops once the data is input_timeout_s old and says why, the
navigator's status (still controlling) carries that reason until the data returns, the
robot brakes to a standstill, and it drives on and reaches the goal when the data returns,
without a recovery (a sensor fault is not a stuck robot).
Timing is in sim time, from trajectory.csv (ground truth) and the recorder's stamps.
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.environ.get("VEER_REPO_ROOT", os.path.join(HERE, "..", ".."))
WORLD = os.path.join(HERE, "worlds", "long_hall.yaml")
STACK = os.path.join(REPO, "tests", "fault_injection", "launch", "scenario_nav_faults.launch.yaml")
PARAMS = [os.path.join(REPO, "params", "robot_paper.yaml"),
          os.path.join(HERE, "params", "lean_laser.yaml")]

INPUT_TIMEOUT_S = 0.5   # dwa_controller.input_timeout_s (params/robot_paper.yaml)
CONTROL_PERIOD_S = 0.05  # 20 Hz
NAVIGATOR_PERIOD_S = 0.05  # navigator.frequency: it reads the controller's word at its step
DEC_V = 0.3              # braking of the controller and the base (m/s^2)
SCAN_PERIOD_S = 0.04     # 25 Hz: the last scan before a fault is at most this old at its start


def run_faults(name, schedules):
    """Runs the hall with `schedules` ({component: parameters}); returns (result, rows, events)
    with rows (t, v, v_cmd) of trajectory.csv and events the recorder's lines."""
    out = tempfile.mkdtemp(prefix="veer_sensor_faults_%s_" % name)
    status = os.path.join(out, "status.jsonl")
    params = {c: {"ros__parameters": dict(p, absolute_times=True)} for c, p in schedules.items()}
    params["status_recorder"] = {"ros__parameters": {"output_file": status}}
    faults = os.path.join(out, "faults.yaml")
    with open(faults, "w") as f:
        json.dump(params, f)  # JSON is YAML
    p = subprocess.run(["veer", "scenario", "run", WORLD, "--stack", STACK, "--params", *PARAMS,
                        faults, "--out", out, "--no-report", "--quiet"],
                       capture_output=True, text=True, timeout=400)
    if not os.path.exists(os.path.join(out, "result.json")):
        raise AssertionError("veer scenario run ended with status %d and no result.json: %s"
                             % (p.returncode, p.stderr[-3000:]))
    with open(os.path.join(out, "result.json")) as f:
        result = json.load(f)
    result["stderr"] = p.stderr
    with open(os.path.join(out, "trajectory.csv")) as f:
        rows = [(float(r["t"]), float(r["v"]), float(r["v_cmd"])) for r in csv.DictReader(f)]
    with open(status) as f:
        events = [json.loads(line) for line in f]
    shutil.rmtree(out)
    return result, rows, events


def stop_reasons(events):
    return [(e["t"], e["stop_reason"]) for e in events if e["topic"] == "dwa/diagnostics"]


def nav_statuses(events):
    return [(e["t"], e["state"], e["reason"]) for e in events if e["topic"] == "navigation/status"]


class FaultChecks(unittest.TestCase):
    """The checks of one fault in a run of the hall."""

    def speed_at(self, t):
        return min(self.rows, key=lambda r: abs(r[0] - t))[1]

    def check_stop_and_resume(self, start, duration, reason, full_stop=True):
        """Returns the stop_reason said."""
        end = start + duration
        reasons = stop_reasons(self.events)
        said = [(t, r) for t, r in reasons if t >= start and r]
        self.assertTrue(said, "no stop_reason after the fault at %g s: %s" % (start, reasons))
        t_said, text = said[0]
        self.assertIn(reason, text)
        # Not before the data is input_timeout_s old, and at the first control cycle after.
        self.assertGreaterEqual(t_said - start, INPUT_TIMEOUT_S - SCAN_PERIOD_S - 1e-6)
        self.assertLessEqual(t_said - start, INPUT_TIMEOUT_S + CONTROL_PERIOD_S + 1e-6)
        # From then until the data returns the base receives zero commands.
        held = [v_cmd for t, _, v_cmd in self.rows if t_said + CONTROL_PERIOD_S <= t < end]
        self.assertTrue(held and all(v == 0.0 for v in held), held)
        v0 = self.speed_at(start)
        self.assertGreater(v0, 0.3, "the robot was not driving when the fault began")
        if full_stop:
            stopped = [t for t, v, _ in self.rows if start < t < end and abs(v) < 1e-3]
            self.assertTrue(stopped, "the robot never came to a standstill during the fault")
            t_zero = stopped[0]
            # Braking from v0 at dec_v, from the moment the controller stopped commanding.
            self.assertLessEqual(t_zero - start, INPUT_TIMEOUT_S + CONTROL_PERIOD_S + v0 / DEC_V + 0.2)
            sys.stderr.write("%s at %g s: '%s' after %.2f s, standstill after %.2f s (sim)\n"
                             % (self.id().split(".")[-1], start, text, t_said - start, t_zero - start))
        else:
            self.assertLess(self.speed_at(end), v0 - 0.1, "the robot did not brake")
        # The data returns: the reason clears within a control cycle or two and it drives on.
        cleared = [t for t, r in reasons if t > t_said and not r]
        self.assertTrue(cleared, "the stop_reason never cleared: %s" % reasons)
        self.assertGreaterEqual(cleared[0], end)
        self.assertLessEqual(cleared[0], end + 2 * CONTROL_PERIOD_S + 1e-6)
        # It drives on: faster than 0.2 m/s within 4 s of the data's return (the space-time
        # planner speeds up from a standstill more gently than the DWA did: 0.26 and 0.27 m/s
        # after 4 s in two of these faults, where the DWA reached 0.3).
        self.assertGreater(max(v for t, v, _ in self.rows if end < t < end + 4.0), 0.2)
        self.check_status_says_why(start, duration, text)
        return text

    def check_status_says_why(self, start, duration, text):
        """navigation/status, still CONTROLLING, carries the controller's reason `text` from
        the controller's first word on (within a navigator step) until the data returns, and
        goes back to following the plan after; no recovery meanwhile."""
        end = start + duration
        t_said = [t for t, r in stop_reasons(self.events) if t >= start and r][0]
        during = [(t, s, r) for t, s, r in nav_statuses(self.events) if start <= t < end + 0.5]
        self.assertTrue(during, nav_statuses(self.events))
        told = [(t, s, r) for t, s, r in during if r == "controller stopped: " + text]
        self.assertTrue(told, during)
        self.assertEqual(told[0][1], "controlling")
        self.assertLessEqual(told[0][0] - t_said, NAVIGATOR_PERIOD_S + 1e-6)
        self.assertTrue(all(s == "controlling" for _, s, _ in during), during)
        back = [t for t, s, r in during if t > told[0][0] and r == "following the plan"]
        self.assertTrue(back, during)
        self.assertGreaterEqual(back[0], end)
        self.assertLessEqual(back[0], end + 2 * CONTROL_PERIOD_S + NAVIGATOR_PERIOD_S + 1e-6)

    def check_reached_the_goal(self):
        """The goal is reached without a collision, and the navigator held it through every
        fault without a recovery: a sensor fault is not a stuck robot."""
        self.assertEqual(self.result["outcome"], "succeeded", self.result["stderr"][-3000:])
        self.assertEqual(self.result["collisions"], 0)
        nav = nav_statuses(self.events)
        self.assertEqual([s for _, s, _ in nav][:2], ["planning", "controlling"])
        self.assertTrue({s for _, s, _ in nav} <= {"planning", "controlling", "succeeded"}, nav)
        self.assertEqual(self.result["navigation"]["recoveries"], 0, self.result["navigation"])


class ScanFaults(FaultChecks):
    """Dropout for 1 s and for 3 s, all +inf for 3 s and all NaN for 3 s, one after the other."""

    @classmethod
    def setUpClass(cls):
        cls.result, cls.rows, cls.events = run_faults("scan", {"fault_injector": {
            "faults": {"topic": ["scan"] * 4, "mode": ["drop", "drop", "all_inf", "all_nan"],
                       "start_s": [4.0, 9.0, 16.0, 23.0], "duration_s": [1.0, 3.0, 3.0, 3.0]}}})

    def test_a_one_second_dropout_stops_the_commands_and_the_robot_drives_on(self):
        # 1 s is less than input_timeout_s plus braking from 0.5 m/s: the robot slows, then
        # speeds up again without reaching a standstill.
        self.check_stop_and_resume(4.0, 1.0, "no scan for 0.5", full_stop=False)

    def test_b_a_three_second_dropout_stops_the_robot(self):
        self.check_stop_and_resume(9.0, 3.0, "no scan for 0.5")

    def test_c_a_laser_of_only_inf_stops_the_robot(self):
        said = self.check_stop_and_resume(16.0, 3.0, "no valid scan for 0.5")
        self.assertIn("its 360 readings are all +inf", said)

    def test_d_a_laser_of_only_nan_stops_the_robot(self):
        said = self.check_stop_and_resume(23.0, 3.0, "no valid scan for 0.5")
        self.assertIn("its 360 readings are all NaN", said)

    def test_e_the_robot_reaches_the_goal(self):
        self.check_reached_the_goal()


class OdometryAndTfFaults(FaultChecks):
    """Odometry that stops, tf that stops, tf whose stamps stop moving, and a component whose
    callback throws (the injector on the scan; VEER_ON_EXCEPTION unset), 3 s each."""

    @classmethod
    def setUpClass(cls):
        cls.result, cls.rows, cls.events = run_faults("odom_tf", {"fault_injector": {
            "faults": {"topic": ["odom", "tf", "tf", "scan"],
                       "mode": ["drop", "drop", "stale_stamp", "throw"],
                       "start_s": [4.0, 11.0, 18.0, 25.0], "duration_s": [3.0, 3.0, 3.0, 3.0]}}})

    def test_a_odometry_that_stops_stops_the_robot(self):
        self.check_stop_and_resume(4.0, 3.0, "no odometry for 0.5")

    def test_b_tf_that_stops_stops_the_robot(self):
        self.check_stop_and_resume(11.0, 3.0, "the robot's pose is stale")

    def test_c_tf_with_stale_stamps_stops_the_robot(self):
        self.check_stop_and_resume(18.0, 3.0, "the robot's pose is stale")

    def test_d_a_callback_that_throws_is_reported_and_the_rest_runs_on(self):
        # The injector's scan callback throws: the runtime names the node, the callback and
        # the exception; every other component runs on, and the controller stops on the
        # scans that no longer come.
        self.check_stop_and_resume(25.0, 3.0, "no scan for 0.5")
        self.assertIn("callback fault in node 'fault_injector': the subscription on '/scan_in' "
                      "threw: fault 3 injected (scan: throw from 25 s for 3 s)", self.result["stderr"])

    def test_e_the_robot_reaches_the_goal(self):
        self.check_reached_the_goal()


class FrozenOdometry(FaultChecks):
    """Odometry that keeps coming but does not move on: frozen (the last message again and
    again, stamp and all) for 3 s, its stamp stuck while the data flows (stale_stamp) for 3 s,
    and frozen for 12 s, longer than the navigator's progress_time (10 s). The controller
    judges odometry by its stamp; the navigator says why the robot stands and runs no
    recovery: a sensor fault is not a stuck robot."""

    @classmethod
    def setUpClass(cls):
        cls.result, cls.rows, cls.events = run_faults("odom_frozen", {"fault_injector": {
            "faults": {"topic": ["odom"] * 3, "mode": ["freeze", "stale_stamp", "freeze"],
                       "start_s": [4.0, 11.0, 18.0], "duration_s": [3.0, 3.0, 12.0]}}})

    FROZEN = "odometry on '/odom' is frozen: its stamp has not advanced for 0.500000 s"

    def test_a_frozen_odometry_stops_the_robot(self):
        self.assertEqual(self.check_stop_and_resume(4.0, 3.0, self.FROZEN), self.FROZEN)

    def test_b_odometry_with_a_stuck_stamp_stops_the_robot(self):
        # The data flows on, its stamp held: the same to a controller that reads the stamp.
        self.assertEqual(self.check_stop_and_resume(11.0, 3.0, self.FROZEN), self.FROZEN)

    def test_c_a_fault_longer_than_progress_time_runs_no_recovery(self):
        # The robot stands 11.5 s, longer than progress_time (10 s): the navigator's status
        # says why all along and it waits (check_reached_the_goal: no recovery at all).
        self.assertEqual(self.check_stop_and_resume(18.0, 12.0, self.FROZEN), self.FROZEN)

    def test_d_the_robot_reaches_the_goal(self):
        self.check_reached_the_goal()


class StaleLocalizationAndCostmap(FaultChecks):
    """map -> odom alone going stale (what a dead AMCL or SLAM leaves), a local costmap that
    gets no scans while the controller does, and a frozen laser (the same scan again and
    again, stamp and all), 3 s each."""

    @classmethod
    def setUpClass(cls):
        cls.result, cls.rows, cls.events = run_faults("stale", {
            "fault_injector": {"tf_child_frames": ["odom"], "faults": {
                "topic": ["tf", "scan"], "mode": ["drop", "freeze"], "start_s": [4.0, 18.0],
                "duration_s": [3.0, 3.0]}},
            "costmap_fault_injector": {"faults": {
                "topic": ["scan"], "mode": ["drop"], "start_s": [11.0], "duration_s": [3.0]}}})

    def test_a_a_stale_map_to_odom_stops_the_robot(self):
        self.check_stop_and_resume(4.0, 3.0, "the transform from 'map' to 'odom' is stale")

    def test_b_a_local_costmap_without_scans_stops_the_robot(self):
        self.check_stop_and_resume(11.0, 3.0, "the local costmap '/local_costmap' has had no scan")

    def test_c_a_frozen_laser_stops_the_robot(self):
        self.check_stop_and_resume(18.0, 3.0, "the local costmap '/local_costmap' has had no scan")

    def test_d_the_robot_reaches_the_goal(self):
        self.check_reached_the_goal()


if __name__ == "__main__":
    unittest.main()

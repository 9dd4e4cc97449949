"""Cyclone DDS against the running paper case 1 stack (`veer launch paper_case1.launch.yaml`).

A second DDS implementation, with the types compiled from the same .idl files by its own IDL
compiler, is what a ROS 2 node on rmw_cyclonedds_cpp would be on the wire: if it decodes our
topics, finds our nodes and our QoS, and the stack acts on what it publishes, the wire facts of
ros2-interop.md hold independently of Veer's own encoder and tools.
"""
import math
import os
import time
import unittest

import interop_support as s

# ros2-interop.md section 4, the table of RIHS01 hashes (the test vectors).
TYPE_HASH = {
    "std_msgs::msg::dds_::String_":
        "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18",
    "geometry_msgs::msg::dds_::Twist_":
        "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a",
    "geometry_msgs::msg::dds_::PoseStamped_":
        "RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8",
    "geometry_msgs::msg::dds_::PoseWithCovarianceStamped_":
        "RIHS01_26432f9803e43727d3c8f668d1fdb3c630f548af631e2f4e31382371bfea3b6e",
    "nav_msgs::msg::dds_::Odometry_":
        "RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0",
    "nav_msgs::msg::dds_::OccupancyGrid_":
        "RIHS01_8d348150c12913a31ee0ec170fbf25089e4745d17035792a1ba94d6f0bc0cfc7",
    "nav_msgs::msg::dds_::Path_":
        "RIHS01_1957a5bb3cee5da65c4e52e52b65a93df227efce4c20f8458b36e73066ca334b",
    "sensor_msgs::msg::dds_::LaserScan_":
        "RIHS01_64c191398013af96509d518dac71d5164f9382553fce5c1f8cca5be7924bd828",
    "tf2_msgs::msg::dds_::TFMessage_":
        "RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087",
    "rcl_interfaces::msg::dds_::Log_":
        "RIHS01_e28ce254ca8abc06abf92773b74602cdbf116ed34fbaf294fb9f81da9f318eac",
    "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_":
        "RIHS01_91a0593bacdcc50ea9bdcf849a938b128412cc1ea821245c663bcd26f83c295e",
}

# DESIGN.md, "Topics, frames and QoS": (DDS topic, kind) -> (DDS type, reliability, durability).
DESIGN_QOS = {
    ("rt/scan", "writer"): ("sensor_msgs::msg::dds_::LaserScan_", "best_effort", "volatile"),
    ("rt/odom", "writer"): ("nav_msgs::msg::dds_::Odometry_", "reliable", "volatile"),
    ("rt/tf", "writer"): ("tf2_msgs::msg::dds_::TFMessage_", "reliable", "volatile"),
    ("rt/tf_static", "writer"): ("tf2_msgs::msg::dds_::TFMessage_", "reliable", "transient_local"),
    ("rt/clock", "writer"): ("rosgraph_msgs::msg::dds_::Clock_", "best_effort", "volatile"),
    ("rt/cmd_vel", "writer"): ("geometry_msgs::msg::dds_::Twist_", "reliable", "volatile"),
    ("rt/map", "writer"): ("nav_msgs::msg::dds_::OccupancyGrid_", "reliable", "transient_local"),
    ("rt/global_costmap/costmap", "writer"):
        ("nav_msgs::msg::dds_::OccupancyGrid_", "reliable", "transient_local"),
    ("rt/local_costmap/costmap", "writer"):
        ("nav_msgs::msg::dds_::OccupancyGrid_", "reliable", "transient_local"),
    ("rt/plan", "writer"): ("nav_msgs::msg::dds_::Path_", "reliable", "volatile"),
    ("rt/local_plan", "writer"): ("nav_msgs::msg::dds_::Path_", "reliable", "volatile"),
    ("rt/rosout", "writer"): ("rcl_interfaces::msg::dds_::Log_", "reliable", "transient_local"),
    ("ros_discovery_info", "writer"):
        ("rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_", "reliable", "transient_local"),
    # Readers are volatile, so that `ros2 topic pub` (volatile) matches them.
    ("rt/goal_pose", "reader"): ("geometry_msgs::msg::dds_::PoseStamped_", "reliable", "volatile"),
    ("rt/cmd_vel", "reader"): ("geometry_msgs::msg::dds_::Twist_", "reliable", "volatile"),
    ("rt/scan", "reader"): ("sensor_msgs::msg::dds_::LaserScan_", "best_effort", "volatile"),
    ("rt/odom", "reader"): ("nav_msgs::msg::dds_::Odometry_", "reliable", "volatile"),
    ("rt/plan", "reader"): ("nav_msgs::msg::dds_::Path_", "reliable", "volatile"),
}

STACK_NODES = {"simulator", "global_costmap", "local_costmap", "planner", "dwa_controller"}
GOAL = (9.0, 3.0)  # the world's goal, as in the acceptance command


@unittest.skipIf(s.probe_missing(), s.probe_missing() or "")
class CycloneAgainstTheStack(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # The stack's Foxglove bridge on a free port: other tests may be serving 8765.
        s.launch_stack(cls, os.path.join(s.REPO, "launch-scripts", "paper_case1.launch.yaml"),
                       "veer-interop-", args=["bridge_port:=0"])
        # /rosout is transient local with a lifespan of 10 s (rcl's profile): listen from the
        # start to see the start-up lines.
        cls.rosout = s.probe_stream(["echo", "/rosout", "rcl_interfaces/msg/Log", "--qos",
                                     "discovery"], cls.env, timeout=300)
        cls.addClassCleanup(cls.rosout.stop)

    def setUp(self):
        self.assertTrue(self.stack.alive(), "the stack exited:\n" + self.stack.output()[-3000:])

    # ------------------------------------------------------------------ helpers

    def discovery_snapshots(self, want_nodes, timeout=60.0):
        """Latest ParticipantEntitiesInfo per gid, once want_nodes are all named."""
        p = s.probe_stream(["discovery"], self.env, timeout=timeout)
        self.addCleanup(p.stop)
        latest = {}

        def done(o):
            # Snapshots come on every change, nodes first and their endpoints after: wait
            # for one where every wanted node has both.
            latest[o["gid"]] = o
            complete = {n["name"] for snap in latest.values() for n in snap["nodes"]
                        if n["readers"] and n["writers"]}
            return want_nodes <= complete
        found = p.wait_for(done, timeout)
        self.assertIsNotNone(found, "nodes %s not all on ros_discovery_info; saw %s" % (
            sorted(want_nodes), latest))
        return latest

    def endpoints(self, want, timeout=60.0, keys=()):
        """Remote participants and endpoints, once every (topic, kind) of want and every
        endpoint key of keys was seen."""
        p = s.probe_stream(["endpoints"], self.env, timeout=timeout)
        self.addCleanup(p.stop)
        seen = {"participant": {}, "writer": {}, "reader": {}}

        def done(o):
            seen[o["kind"]][o["key"]] = o
            have = {(e["topic"], k) for k in ("writer", "reader") for e in seen[k].values()}
            return set(want) <= have and set(keys) <= set(seen["writer"]) | set(seen["reader"])
        found = p.wait_for(done, timeout)
        self.assertIsNotNone(found, "not all of %s discovered" % sorted(want))
        return seen

    # ------------------------------------------------------------------ tests

    def test_discovery_info_names_every_component(self):
        snaps = self.discovery_snapshots(STACK_NODES)
        nodes = [n for snap in snaps.values() for n in snap["nodes"]]
        named = {n["name"]: n for n in nodes}
        for name in STACK_NODES:
            self.assertEqual(named[name]["namespace"], "/")
            self.assertTrue(named[name]["writers"], name + " lists no writers")
            self.assertTrue(named[name]["readers"], name + " lists no readers")
        for gid in snaps:
            # The participant GUID: 12-byte prefix, entity id 00 00 01 c1 (ros2-interop.md 5).
            self.assertEqual(len(gid), 32)
            self.assertTrue(gid.endswith("000001c1"), gid)

    def test_user_data_type_names_and_qos_as_design_md(self):
        seen = self.endpoints(DESIGN_QOS.keys())
        veer_parts = {e["participant_key"] for e in seen["writer"].values()
                      if e["topic"] == "ros_discovery_info"}  # not the other Cyclone probes
        self.assertTrue(veer_parts)
        for key in veer_parts:
            # "enclave=/;" and rmw's trailing NUL: 11 bytes.
            self.assertEqual(bytes.fromhex(seen["participant"][key]["user_data"] or ""),
                             b"enclave=/;\x00")
        checked = set()
        for kind in ("writer", "reader"):
            for e in seen[kind].values():
                if e["participant_key"] not in veer_parts:
                    continue
                key = (e["topic"], kind)
                ud = bytes.fromhex(e["user_data"] or "")
                self.assertTrue(ud.startswith(b"typehash=RIHS01_") and ud.endswith(b";"),
                                "%s %s user data %r" % (kind, e["topic"], ud))
                self.assertEqual(len(ud), len("typehash=RIHS01_;") + 64)
                if e["type"] in TYPE_HASH:
                    self.assertEqual(ud.decode(), "typehash=%s;" % TYPE_HASH[e["type"]],
                                     "%s %s" % (kind, e["topic"]))
                self.assertRegex(e["type"], r"^[a-z0-9_]+::(msg|srv|action)::dds_::[A-Za-z0-9_]+_$")
                self.assertRegex(e["topic"], r"^(rt/|rq/.*Request$|rr/.*Reply$|ros_discovery_info$)")
                if key in DESIGN_QOS:
                    dds_type, rel, dur = DESIGN_QOS[key]
                    self.assertEqual((e["type"], e["reliability"], e["durability"]),
                                     (dds_type, rel, dur), "%s %s" % (kind, e["topic"]))
                    checked.add(key)
                # An action's status is transient local (rcl_action's profile) for its clients.
                if kind == "reader" and e["topic"].startswith("rt/") and e["topic"] not in (
                        "rt/map", "rt/tf_static", "rt/global_costmap/costmap",
                        "rt/local_costmap/costmap", "rt/sim/status") and not e[
                            "topic"].endswith("/_action/status"):
                    self.assertEqual(e["durability"], "volatile", e["topic"])
        self.assertEqual(checked, set(DESIGN_QOS))

    def test_gids_are_the_guids_discovery_announces(self):
        # A node lists its endpoints as it creates them, and a loaded machine can take the
        # snapshot before the last ones: read both again until the snapshot lists every
        # endpoint Cyclone discovered for the participant (or the deadline; then the
        # assertions below say what is missing).
        deadline = time.monotonic() + 120
        while True:
            snaps = self.discovery_snapshots(STACK_NODES | {"navigator"})
            stack_gid = next(g for g, snap in snaps.items()
                             if {n["name"] for n in snap["nodes"]} >= STACK_NODES)
            listed = {g for n in snaps[stack_gid]["nodes"] for g in n["writers"] + n["readers"]}
            seen = self.endpoints([("rt/plan", "writer"), ("rt/goal_pose", "reader")],
                                  keys=listed)
            own = {k for kind in ("writer", "reader") for k, e in seen[kind].items()
                   if e["participant_key"] == stack_gid and
                   e["topic"] not in ("ros_discovery_info", "rt/rosout")}
            if own <= listed or time.monotonic() > deadline:
                break
        self.assertIn(stack_gid, seen["participant"], "the gid is not the participant's GUID")
        writers = {k for k, e in seen["writer"].items() if e["participant_key"] == stack_gid}
        readers = {k for k, e in seen["reader"].items() if e["participant_key"] == stack_gid}
        listed_w = {w for n in snaps[stack_gid]["nodes"] for w in n["writers"]}
        listed_r = {r for n in snaps[stack_gid]["nodes"] for r in n["readers"]}
        # Every gid a node lists is a DataWriter/DataReader GUID of that participant, and
        # every endpoint but ros_discovery_info's own belongs to a node.
        self.assertTrue(listed_w <= writers, listed_w - writers)
        self.assertTrue(listed_r <= readers, listed_r - readers)
        unlisted = {seen["writer"][k]["topic"] for k in writers - listed_w}
        self.assertTrue(unlisted <= {"ros_discovery_info", "rt/rosout"}, unlisted)
        unlisted = {seen["reader"][k]["topic"] for k in readers - listed_r}
        self.assertTrue(unlisted <= {"ros_discovery_info"}, unlisted)
        for g in listed_w | listed_r:
            self.assertEqual(g[:24], stack_gid[:24], "gid prefix is not the participant's")
            self.assertEqual(int(g[-2:], 16) & 0x04 != 0, g in listed_r, g)

    def test_scan_is_decoded(self):
        rc, objs, err = s.probe(["echo", "/scan", "sensor_msgs/msg/LaserScan", "--qos", "sensor",
                                 "--count", "2"], self.env, timeout=60)
        self.assertEqual(rc, 0, err)
        for m in objs:
            self.assertEqual(m["frame_id"], "laser")
            self.assertEqual(m["n_ranges"], 1440)  # params/robot_paper.yaml: laser.beams
            self.assertAlmostEqual(m["angle_min"], -math.pi, places=5)
            self.assertAlmostEqual(m["angle_increment"], math.radians(0.25), places=6)
            self.assertAlmostEqual(m["range_min"], 0.5, places=6)
            self.assertAlmostEqual(m["range_max"], 35.0, places=5)
            self.assertGreater(m["n_finite"], 100)  # walls all round, 10 m x 6 m
            self.assertGreaterEqual(m["finite_min"], 0.5 - 0.1)
            self.assertLessEqual(m["finite_max"], 35.0)

    def test_map_is_decoded_from_the_latched_writer(self):
        rc, objs, err = s.probe(["echo", "/map", "nav_msgs/msg/OccupancyGrid", "--qos", "latched",
                                 "--count", "1"], self.env, timeout=60)
        self.assertEqual(rc, 0, err)
        m = objs[0]
        self.assertEqual(m["frame_id"], "map")
        self.assertAlmostEqual(m["resolution"], 0.05, places=6)
        self.assertEqual(m["n_data"], m["width"] * m["height"])
        self.assertGreaterEqual(m["width"] * 0.05, 10.0 - 1e-6)  # the world is 10 m x 6 m
        self.assertGreaterEqual(m["height"] * 0.05, 6.0 - 1e-6)
        self.assertGreater(m["occupied"], 0)
        self.assertGreater(m["free"], m["occupied"])
        self.assertEqual(m["other"], 0)

    def test_parameter_services(self):
        rc, objs, err = s.probe(["param-list", "/dwa_controller"], self.env, timeout=60)
        self.assertEqual(rc, 0, err)
        names = objs[-1]["reply"]["names"]
        for n in ("alpha", "beta", "gamma", "max_v", "use_sim_time"):
            self.assertIn(n, names)
        rc, objs, err = s.probe(["param-get", "/dwa_controller", "alpha", "beta", "gamma",
                                 "no_such_parameter"], self.env, timeout=60)
        self.assertEqual(rc, 0, err)
        values = objs[-1]["reply"]["values"]
        # params/paper_case1.yaml (Table 1, case 1); an unknown name is PARAMETER_NOT_SET.
        self.assertEqual(values[:3], [{"type": 3, "value": 0.85}, {"type": 3, "value": 0.15},
                                      {"type": 3, "value": 0.1}])
        self.assertEqual(values[3]["type"], 0)
        rc, objs, err = s.probe(["param-set", "/dwa_controller", "alpha", "0.9"], self.env,
                                timeout=60)
        self.assertEqual(rc, 0, err)
        self.assertEqual(objs[-1]["reply"]["results"], [{"successful": True, "reason": ""}])
        rc, objs, err = s.probe(["param-get", "/dwa_controller", "alpha"], self.env, timeout=60)
        self.assertEqual(objs[-1]["reply"]["values"], [{"type": 3, "value": 0.9}])
        # Out of the declared range (0..100): refused with a reason, value unchanged.
        rc, objs, err = s.probe(["param-set", "/dwa_controller", "alpha", "-1"], self.env,
                                timeout=60)
        result = objs[-1]["reply"]["results"][0]
        self.assertFalse(result["successful"])
        self.assertTrue(result["reason"])
        rc, objs, err = s.probe(["param-set", "/dwa_controller", "alpha", "0.85"], self.env,
                                timeout=60)
        self.assertEqual(objs[-1]["reply"]["results"][0]["successful"], True)

    def test_rosout_carries_the_log_lines(self):
        m = self.rosout.find(lambda o: o["name"] == "simulator" and
                             "world 'paper_case1'" in o["msg"], 60)
        self.assertIsNotNone(m, "the simulator's start-up line is not on /rosout: %s" % [
            o for o in self.rosout.objects() if o.get("name") == "simulator"])
        self.assertIn(m["level"], (10, 20, 30, 40, 50))
        self.assertTrue(m["msg"])
        # rcutils stamps log lines with the system time, also on sim time (the stack here runs
        # on the simulator's clock, which starts at 0).
        self.assertGreater(m["stamp"][0], 1_000_000_000, m)

    def test_zz_goal_pose_moves_the_robot(self):
        """Runs last (it sets the robot going). /initialpose: test_cyclone_amcl.py."""
        plan = s.probe_stream(["echo", "/plan", "nav_msgs/msg/Path"], self.env, timeout=120)
        cmd = s.probe_stream(["echo", "/cmd_vel", "geometry_msgs/msg/Twist"], self.env,
                             timeout=120)
        odom = s.probe_stream(["echo", "/odom", "nav_msgs/msg/Odometry"], self.env, timeout=120)
        for p in (plan, cmd, odom):
            self.addCleanup(p.stop)
        start = odom.wait_for(lambda o: True, 60)
        self.assertIsNotNone(start, "no /odom")
        self.assertEqual((start["frame_id"], start["child_frame_id"]), ("odom", "base_link"))
        # Wait for every subscriber of goal_pose in the stack (the navigator, or the planner
        # and the controller without it) to be matched before publishing.
        seen = self.endpoints([("rt/goal_pose", "reader")])
        readers = [e for e in seen["reader"].values() if e["topic"] == "rt/goal_pose"]
        rc, objs, err = s.probe(["pub", "/goal_pose", "geometry_msgs/msg/PoseStamped",
                                 str(GOAL[0]), str(GOAL[1]), "0", "--frame", "map",
                                 "--readers", str(len(readers))], self.env, timeout=60)
        self.assertEqual(rc, 0, err + str(objs))
        p = plan.wait_for(lambda o: o["n_poses"] >= 2 and math.hypot(
            o["last"][0] - GOAL[0], o["last"][1] - GOAL[1]) < 0.6, 60)
        self.assertIsNotNone(p, "no plan to the goal on /plan")
        self.assertEqual(p["frame_id"], "map")
        c = cmd.wait_for(lambda o: o["linear"][0] > 0.05, 60)
        self.assertIsNotNone(c, "no forward command on /cmd_vel")
        moved = odom.wait_for(lambda o: math.hypot(o["x"] - start["x"], o["y"] - start["y"]) > 0.5,
                              60)
        self.assertIsNotNone(moved, "the robot did not move")


if __name__ == "__main__":
    unittest.main()

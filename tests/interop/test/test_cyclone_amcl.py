"""Cyclone DDS sets AMCL's pose with /initialpose, as RViz's "2D Pose Estimate" does.

The stack (tests/interop/launch/amcl_initialpose.launch.yaml: the simulator in real time
without fake localization, and AMCL on the simulator's map) starts AMCL from a wrong pose, far
from the robot. A Cyclone client publishes a geometry_msgs/PoseWithCovarianceStamped on
/initialpose at the robot's true pose (frame map, covariance 0.25 m² in x and y, 0.0685 rad² in
yaw: RViz's values) and reads back, through Cyclone, /amcl_pose, /particle_cloud and the
map -> odom transform AMCL broadcasts: all three must move to the pose it sent.
"""
import math
import os
import unittest

import interop_support as s

TRUE_POSE = (1.0, 3.0, 0.0)  # paper_case1's start, where the robot stays (nothing drives it)
WRONG_POSE = (2.5, 1.2, 1.2)  # the launch file's defaults: AMCL's start, 2.3 m away
XY_TOL = 0.25  # m: the published pose's sigma is 0.5 m; the laser pulls the estimate to truth
YAW_TOL = 0.15  # rad


def angle_diff(a, b):
    return math.atan2(math.sin(a - b), math.cos(a - b))


def compose(a, b):
    """a * b for planar poses (x, y, yaw)."""
    c, s_ = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s_ * b[1], a[1] + s_ * b[0] + c * b[1], a[2] + b[2])


@unittest.skipIf(s.probe_missing(), s.probe_missing() or "")
class CycloneInitialPoseMovesAmcl(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        s.launch_stack(cls, os.path.join(s.LAUNCH_DIR, "amcl_initialpose.launch.yaml"),
                       "veer-interop-amcl-")

    def near(self, o, pose, what):
        d = math.hypot(o["x"] - pose[0], o["y"] - pose[1])
        self.assertLess(d, XY_TOL, "%s %s is %.2f m from %s" % (what, o, d, pose))
        self.assertLess(abs(angle_diff(o["yaw"], pose[2])), YAW_TOL, "%s %s" % (what, o))

    def test_initialpose_moves_amcl_pose_particles_and_map_to_odom(self):
        amcl = s.probe_stream(["echo", "/amcl_pose", "geometry_msgs/msg/PoseWithCovarianceStamped",
                               "--qos", "latched"], self.env, timeout=240)
        cloud = s.probe_stream(["echo", "/particle_cloud", "geometry_msgs/msg/PoseArray"],
                               self.env, timeout=240)
        tf = s.probe_stream(["echo", "/tf", "tf2_msgs/msg/TFMessage"], self.env, timeout=240)
        odom = s.probe_stream(["echo", "/odom", "nav_msgs/msg/Odometry"], self.env, timeout=240)
        for p in (amcl, cloud, tf, odom):
            self.addCleanup(p.stop)

        # Before: AMCL localizes where it was told at start-up, not where the robot is.
        first = amcl.find(lambda o: o["frame_id"] == "map", 90)
        self.assertIsNotNone(first, "no /amcl_pose from the wrong start pose:\n" +
                             self.stack.output()[-3000:])
        self.assertGreater(math.hypot(first["x"] - TRUE_POSE[0], first["y"] - TRUE_POSE[1]), 1.0,
                           "AMCL already at the true pose before /initialpose: %s" % first)

        # RViz's "2D Pose Estimate", from Cyclone, once AMCL's reader has matched (the probe's
        # writer is reliable and volatile, as RViz's). Sent 8 times, 0.5 s apart: each one
        # restarts the filter there, and the cloud is published (volatile) only after such an
        # update while the robot stands still, so the cloud reader gets one even if it
        # matched late.
        rc, objs, err = s.probe(["pub", "/initialpose",
                                 "geometry_msgs/msg/PoseWithCovarianceStamped",
                                 str(TRUE_POSE[0]), str(TRUE_POSE[1]), str(TRUE_POSE[2]),
                                 "--frame", "map", "--readers", "1", "--repeat", "8"],
                                self.env, timeout=60)
        self.assertEqual(rc, 0, err + str(objs))

        def at_true_pose(o):
            return (o["frame_id"] == "map" and
                    math.hypot(o["x"] - TRUE_POSE[0], o["y"] - TRUE_POSE[1]) < XY_TOL and
                    abs(angle_diff(o["yaw"], TRUE_POSE[2])) < YAW_TOL)
        moved = amcl.wait_for(at_true_pose, 90)
        self.assertIsNotNone(moved, "/amcl_pose did not move to %s; last: %s" % (
            TRUE_POSE, amcl.objects()[-3:]))
        self.near(moved, TRUE_POSE, "/amcl_pose")
        # The filter's own spread, not the one sent: positive and below what was sent (0.25 m²).
        self.assertGreater(moved["cov0"], 0.0, moved)
        self.assertLess(moved["cov0"], 0.25 + 1e-9, moved)

        # The particle cloud published with it is centred on the pose.
        c = cloud.wait_for(lambda o: o["n_poses"] > 0 and math.hypot(
            o["mean_x"] - TRUE_POSE[0], o["mean_y"] - TRUE_POSE[1]) < XY_TOL, 60)
        self.assertIsNotNone(c, "/particle_cloud not centred on %s; last: %s" % (
            TRUE_POSE, cloud.objects()[-3:]))
        self.assertEqual(c["frame_id"], "map")
        self.assertLess(abs(angle_diff(c["mean_yaw"], TRUE_POSE[2])), YAW_TOL, c)
        self.assertLess(max(c["std_x"], c["std_y"]), 0.5 + 0.1, c)  # no wider than sent

        # What the rest of the stack reads: map -> odom, with odom -> base_link, puts base_link
        # at the pose sent.
        o = odom.wait_for(lambda o: True, 30)
        self.assertIsNotNone(o, "no /odom")

        def map_odom(msg):
            for t in msg["transforms"]:
                if t["frame_id"] == "map" and t["child_frame_id"] == "odom":
                    base = compose((t["x"], t["y"], t["yaw"]), (o["x"], o["y"], o["yaw"]))
                    if math.hypot(base[0] - TRUE_POSE[0], base[1] - TRUE_POSE[1]) < XY_TOL:
                        return True
            return False
        self.assertIsNotNone(tf.wait_for(map_odom, 60),
                             "map -> odom does not put the robot at %s" % (TRUE_POSE,))


if __name__ == "__main__":
    unittest.main()

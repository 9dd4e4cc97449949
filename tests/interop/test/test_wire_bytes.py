"""The bytes Veer puts on the wire, against layouts computed by hand (XCDR1, ros2-interop.md 3).

interfaces/test checks Twist and TwistStamped byte for byte, and every other type only as
fastddsgen's serializer against Veer's own codec (two encoders of one project). Here each
message is published by Veer (`veer topic pub`, Fast DDS), taken as raw CDR by Cyclone DDS
(veer_cyclone_probe echo --raw) and compared with the bytes this file lays out field by field:
the encapsulation header 00 01 00 00, each primitive aligned to its size from the first byte
after the header, strings as length-with-NUL + bytes + NUL, sequences as a uint32 count, fixed
arrays bare, nested structs inline. The USER_DATA strings and the GID layout are checked on the
live stack in test_cyclone_interop.py (and again here for ros_discovery_info's bytes).
"""
import struct
import time
import unittest

import interop_support as s


class Cdr:
    """A hand layout of one XCDR1 little-endian body."""

    def __init__(self):
        self.b = bytearray()

    def _put(self, fmt, v):
        size = struct.calcsize(fmt)
        self.b += b"\0" * ((-len(self.b)) % size)
        self.b += struct.pack("<" + fmt, v)
        return self

    def u8(self, v): return self._put("B", v)
    def i8(self, v): return self._put("b", v)
    def u32(self, v): return self._put("I", v)
    def i32(self, v): return self._put("i", v)
    def f32(self, v): return self._put("f", v)
    def f64(self, v): return self._put("d", v)

    def string(self, v):
        data = v.encode()
        self.u32(len(data) + 1)
        self.b += data + b"\0"
        return self

    def time(self, sec, nsec): return self.i32(sec).u32(nsec)
    def header(self, sec, nsec, frame): return self.time(sec, nsec).string(frame)
    def xyz(self, x, y, z): return self.f64(x).f64(y).f64(z)
    def pose(self, p, q): return self.xyz(*p).f64(q[0]).f64(q[1]).f64(q[2]).f64(q[3])

    def payload(self):
        return b"\x00\x01\x00\x00" + bytes(self.b)


def pose_yaml(p, q):
    return ("{position: {x: %r, y: %r, z: %r}, orientation: {x: %r, y: %r, z: %r, w: %r}}"
            % (tuple(p) + tuple(q)))


P, Q = (1.5, -2.0, 0.25), (0.0, 0.0, 0.5, 0.75)
COV = [0.5 * i for i in range(36)]

CASES = {
    "geometry_msgs/msg/PoseStamped": (
        "{header: {stamp: {sec: 7, nanosec: 9}, frame_id: map}, pose: %s}" % pose_yaml(P, Q),
        Cdr().header(7, 9, "map").pose(P, Q)),
    "geometry_msgs/msg/PoseWithCovarianceStamped": (
        "{header: {stamp: {sec: -3, nanosec: 1}, frame_id: odom}, pose: {pose: %s, covariance: %s}}"
        % (pose_yaml(P, Q), COV),
        # float64[36] is bare: no count before it.
        (lambda c: [c.f64(v) for v in COV] and c)(Cdr().header(-3, 1, "odom").pose(P, Q))),
    "nav_msgs/msg/Path": (
        "{header: {stamp: {sec: 1, nanosec: 2}, frame_id: map}, poses: ["
        "{header: {stamp: {sec: 3, nanosec: 4}, frame_id: a}, pose: %s}, "
        "{header: {stamp: {sec: 5, nanosec: 6}, frame_id: bcd}, pose: %s}]}"
        % (pose_yaml(P, Q), pose_yaml(Q[:3], (1.0, 0.0, 0.0, 0.0))),
        Cdr().header(1, 2, "map").u32(2).header(3, 4, "a").pose(P, Q)
        .header(5, 6, "bcd").pose(Q[:3], (1.0, 0.0, 0.0, 0.0))),
    "sensor_msgs/msg/LaserScan": (
        "{header: {stamp: {sec: 10, nanosec: 20}, frame_id: laser}, angle_min: -1.5, "
        "angle_max: 1.5, angle_increment: 0.25, time_increment: 0.0, scan_time: 0.04, "
        "range_min: 0.5, range_max: 35.0, ranges: [1.0, 2.5, 30.0], intensities: []}",
        Cdr().header(10, 20, "laser").f32(-1.5).f32(1.5).f32(0.25).f32(0.0).f32(0.04)
        .f32(0.5).f32(35.0).u32(3).f32(1.0).f32(2.5).f32(30.0).u32(0)),
    "nav_msgs/msg/OccupancyGrid": (
        "{header: {stamp: {sec: 0, nanosec: 5}, frame_id: map}, info: {map_load_time: "
        "{sec: 11, nanosec: 12}, resolution: 0.05, width: 3, height: 2, origin: %s}, "
        "data: [-1, 0, 100, 50, 0, -1]}" % pose_yaml(P, Q),
        # The float resolution after the Time, then two uint32, then the Pose at 8.
        (lambda c: [c.i8(v) for v in (-1, 0, 100, 50, 0, -1)] and c)(
            Cdr().header(0, 5, "map").time(11, 12).f32(0.05).u32(3).u32(2).pose(P, Q).u32(6))),
    "tf2_msgs/msg/TFMessage": (
        "{transforms: [{header: {stamp: {sec: 2, nanosec: 3}, frame_id: odom}, "
        "child_frame_id: base_link, transform: {translation: {x: 1.0, y: 2.0, z: 3.0}, "
        "rotation: {x: 0.0, y: 0.0, z: 0.5, w: 0.75}}}]}",
        Cdr().u32(1).header(2, 3, "odom").string("base_link").xyz(1.0, 2.0, 3.0)
        .f64(0.0).f64(0.0).f64(0.5).f64(0.75)),
    "rcl_interfaces/msg/Log": (
        "{stamp: {sec: 4, nanosec: 8}, level: 30, name: dwa_controller, msg: stopping, "
        "file: dwa.cpp, function: cycle, line: 42}",
        Cdr().time(4, 8).u8(30).string("dwa_controller").string("stopping").string("dwa.cpp")
        .string("cycle").u32(42)),
    "std_msgs/msg/String": ("{data: ''}", Cdr().string("")),  # 01 00 00 00 00
}


@unittest.skipIf(s.probe_missing(), s.probe_missing() or "")
class WireBytes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lease = s.DomainLease()
        cls.env = s.localhost_env(cls.lease.id)

    @classmethod
    def tearDownClass(cls):
        cls.lease.release()

    def received(self, ros_type, yaml_text):
        topic = "/interop_bytes/" + ros_type.split("/")[-1].lower()
        raw = s.probe_stream(["echo", topic, ros_type, "--raw", "--count", "1"], self.env,
                             timeout=60)
        self.addCleanup(raw.stop)
        # Published twice a second until Cyclone has one: on a loaded machine a single sample
        # can be sent before Cyclone's reader has matched the writer.
        pub = s.Proc(["veer", "topic", "pub", topic, ros_type, yaml_text, "--rate", "2"],
                     self.env, name="veer topic pub")
        self.addCleanup(pub.stop)
        got = raw.wait_for(lambda o: "hex" in o, 60)
        self.assertIsNotNone(got, "Cyclone received nothing on " + topic)
        return bytes.fromhex(got["hex"])

    def check(self, ros_type):
        yaml_text, layout = CASES[ros_type]
        want = layout.payload()
        got = self.received(ros_type, yaml_text)
        # Fast DDS pads the serialized payload to a multiple of 4 with zeros.
        self.assertEqual(got[:len(want)].hex(), want.hex(), ros_type)
        tail = got[len(want):]
        self.assertLess(len(tail), 4, ros_type)
        self.assertEqual(tail, b"\0" * len(tail))
        self.assertEqual(len(got) % 4, 0)

    def test_pose_stamped(self): self.check("geometry_msgs/msg/PoseStamped")
    def test_pose_with_covariance_stamped(self):
        self.check("geometry_msgs/msg/PoseWithCovarianceStamped")
    def test_path(self): self.check("nav_msgs/msg/Path")
    def test_laser_scan(self): self.check("sensor_msgs/msg/LaserScan")
    def test_occupancy_grid(self): self.check("nav_msgs/msg/OccupancyGrid")
    def test_tf_message(self): self.check("tf2_msgs/msg/TFMessage")
    def test_log(self): self.check("rcl_interfaces/msg/Log")
    def test_empty_string(self): self.check("std_msgs/msg/String")

    def test_discovery_info_bytes(self):
        """ros_discovery_info of a talker: gid (16 raw bytes, the participant GUID), one node
        with namespace and name as bounded strings, then two gid sequences."""
        talker = s.Proc(["veer", "run", "veer_runtime", "veer_demo::Talker"], self.env)
        self.addCleanup(talker.stop)
        raw = s.probe_stream(["echo", "ros_discovery_info",
                              "rmw_dds_common/msg/ParticipantEntitiesInfo", "--raw", "--dds-name",
                              "--qos", "discovery"], self.env, timeout=60)
        self.addCleanup(raw.stop)
        dec = s.probe_stream(["discovery"], self.env, timeout=60)
        self.addCleanup(dec.stop)
        # The node's endpoints appear one by one and ros_discovery_info is republished on each
        # change; the raw reader (transient local, keep last 1) may join after a state the
        # decoding one saw. So: some decoded state of the talker must match some raw sample.
        def layout(snap):
            node = next(n for n in snap["nodes"] if n["name"] == "talker")
            c = Cdr()
            c.b += bytes.fromhex(snap["gid"])
            c.u32(1).string("/").string("talker")
            c.u32(len(node["readers"]))
            for g in node["readers"]:
                c.b += bytes.fromhex(g)
            c.u32(len(node["writers"]))
            for g in node["writers"]:
                c.b += bytes.fromhex(g)
            return c.payload()

        def talker_states():
            return [o for o in dec.objects()
                    if isinstance(o, dict) and any(n.get("name") == "talker" and n.get("writers")
                                                   for n in o.get("nodes", []))]

        snap, got = None, None
        deadline = time.monotonic() + 60
        while got is None and time.monotonic() < deadline:
            raws = [bytes.fromhex(o["hex"]) for o in raw.objects() if isinstance(o, dict) and "hex" in o]
            for state in talker_states():
                want = layout(state)
                if any(r[:len(want)] == want for r in raws):
                    snap, got = state, want
                    break
            time.sleep(0.2)
        self.assertIsNotNone(got, "no ros_discovery_info sample with the layout of a decoded state; "
                             "decoded %s; raw %s" % ([layout(t).hex() for t in talker_states()],
                                                     [o.get("hex") for o in raw.objects()]))
        self.assertEqual(snap["gid"][24:], "000001c1")


if __name__ == "__main__":
    unittest.main()

"""DDS Security the ROS 2 way (docs/security.md): SROS2 keystores made by `veer security`, used
through ROS_SECURITY_KEYSTORE / ROS_SECURITY_ENABLE / ROS_SECURITY_STRATEGY /
ROS_SECURITY_ENCLAVE_OVERRIDE, between real `veer` processes.

Each test leases its own ROS_DOMAIN_ID and makes its keystores for that domain (governance and
permissions name the domain, as SROS2's) in a temporary directory.
"""
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import uuid

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "cli"))
from veer_test_support import REPO, DomainLease, veer, wait_for  # noqa: E402

# Removed from the test's environment: the security variables (each process gets its own) and
# shared memory (the capture must see every message on the loopback UDP).
SECURITY_VARS = ("ROS_SECURITY_KEYSTORE", "ROS_SECURITY_ENABLE", "ROS_SECURITY_STRATEGY",
                 "ROS_SECURITY_ENCLAVE_OVERRIDE", "VEER_SHARED_MEMORY")

# /veer/teleop may publish chatter (and what every node needs), subscribe to anything, use and
# serve any service; it has no permission to publish /cmd_vel.
TELEOP_POLICY = """<?xml version="1.0" encoding="UTF-8"?>
<policy version="0.2.0">
  <enclaves>
    <enclave path="/veer/teleop">
      <profiles>
        <profile ns="/" node="teleop">
          <topics publish="ALLOW">
            <topic>chatter</topic>
            <topic>rosout</topic>
            <topic>parameter_events</topic>
          </topics>
          <topics subscribe="ALLOW">
            <topic>*</topic>
          </topics>
          <services request="ALLOW" reply="ALLOW">
            <service>*</service>
          </services>
        </profile>
      </profiles>
    </enclave>
  </enclaves>
</policy>
"""


def openssl(*args, cwd=None):
    r = subprocess.run(["openssl"] + list(args), capture_output=True, text=True, cwd=cwd)
    if r.returncode != 0:
        raise RuntimeError("openssl %s: %s" % (" ".join(args), r.stderr))
    return r.stdout


def make_sros2_shaped_keystore(root, domain, enclaves):
    """A keystore shaped as `ros2 security create_keystore` / `create_enclave` make it, made
    here with plain openssl (not with veer): ONE CA, `sros2CA`, to which identity_ca.* and
    permissions_ca.* are symlinks; SROS2's governance; permissions with ISO dates carrying a
    UTC offset, as SROS2 on Jazzy writes them."""
    for d in ("public", "private", "enclaves"):
        os.makedirs(os.path.join(root, d))
    cnf = os.path.join(root, "ca.cnf")
    with open(cnf, "w") as f:
        f.write("[req]\ndistinguished_name=dn\nprompt=no\n[dn]\nCN=sros2CA\n"
                "[ca]\nbasicConstraints=critical,CA:TRUE,pathlen:1\n"
                "[leaf]\nbasicConstraints=CA:FALSE\n")
    key, cert = os.path.join(root, "private", "ca.key.pem"), os.path.join(root, "public",
                                                                          "ca.cert.pem")
    openssl("genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out", key)
    openssl("req", "-new", "-x509", "-config", cnf, "-extensions", "ca", "-key", key, "-out",
            cert, "-days", "3650", "-sha256")
    for kind in ("identity_ca", "permissions_ca"):
        os.symlink("ca.cert.pem", os.path.join(root, "public", kind + ".cert.pem"))
        os.symlink("ca.key.pem", os.path.join(root, "private", kind + ".key.pem"))
    gov = os.path.join(root, "enclaves", "governance.xml")
    with open(gov, "w") as f:
        f.write("""<?xml version="1.0" encoding="UTF-8"?>
<dds><domain_access_rules><domain_rule>
 <domains><id>%d</id></domains>
 <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
 <enable_join_access_control>true</enable_join_access_control>
 <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
 <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
 <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
 <topic_access_rules><topic_rule>
  <topic_expression>*</topic_expression>
  <enable_discovery_protection>true</enable_discovery_protection>
  <enable_liveliness_protection>true</enable_liveliness_protection>
  <enable_read_access_control>true</enable_read_access_control>
  <enable_write_access_control>true</enable_write_access_control>
  <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
  <data_protection_kind>ENCRYPT</data_protection_kind>
 </topic_rule></topic_access_rules>
</domain_rule></domain_access_rules></dds>
""" % domain)
    openssl("smime", "-sign", "-text", "-in", gov, "-out", gov[:-3] + "p7s", "-signer", cert,
            "-inkey", key)
    for enclave in enclaves:
        d = os.path.join(root, "enclaves", *enclave.strip("/").split("/"))
        os.makedirs(d)
        for link, target in (("identity_ca.cert.pem", "public/identity_ca.cert.pem"),
                             ("permissions_ca.cert.pem", "public/permissions_ca.cert.pem"),
                             ("governance.p7s", "enclaves/governance.p7s")):
            os.symlink(os.path.relpath(os.path.join(root, target), d), os.path.join(d, link))
        ekey, ecert, csr = (os.path.join(d, n) for n in ("key.pem", "cert.pem", "c.csr"))
        openssl("genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out",
                ekey)
        openssl("req", "-new", "-key", ekey, "-out", csr, "-subj", "/CN=" + enclave.replace(
            "/", "\\/"))
        openssl("x509", "-req", "-in", csr, "-CA", cert, "-CAkey", key, "-set_serial", "4711",
                "-days", "3650", "-sha256", "-extfile", cnf, "-extensions", "leaf", "-out",
                ecert)
        os.remove(csr)
        now = time.time()
        iso = lambda t: time.strftime("%Y-%m-%dT%H:%M:%S+00:00", time.gmtime(t))  # noqa: E731
        topics = "".join("<topic>%s</topic>" % t for t in (
            "ros_discovery_info", "rq/*Request", "rr/*Reply", "rt/*"))
        perm = os.path.join(d, "permissions.xml")
        with open(perm, "w") as f:
            f.write("""<dds><permissions><grant name="%s">
 <subject_name>CN=%s</subject_name>
 <validity><not_before>%s</not_before><not_after>%s</not_after></validity>
 <allow_rule><domains><id>%d</id></domains>
  <publish><topics>%s</topics></publish><subscribe><topics>%s</topics></subscribe>
 </allow_rule><default>DENY</default>
</grant></permissions></dds>
""" % (enclave, enclave, iso(now - 60), iso(now + 86400 * 365), domain, topics, topics))
        openssl("smime", "-sign", "-text", "-in", perm, "-out", os.path.join(
            d, "permissions.p7s"), "-signer", cert, "-inkey", key)


class Capture:
    """Every frame on the loopback interface (AF_PACKET, needs root) while running."""

    def __init__(self):
        self.sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.htons(0x0003))
        self.sock.bind(("lo", 0))
        self.sock.settimeout(0.2)
        self.frames = []
        self.udp_frames = 0
        self.running = True
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        while self.running:
            try:
                frame = self.sock.recv(65535)
            except socket.timeout:
                continue
            except OSError:
                return
            # Ethernet header (14 bytes) + IPv4 with protocol 17 (UDP).
            if len(frame) > 34 and frame[12:14] == b"\x08\x00" and frame[23] == 17:
                self.udp_frames += 1
                self.frames.append(frame)

    def stop(self):
        self.running = False
        self.thread.join(timeout=5)
        self.sock.close()

    def contains(self, needle):
        return any(needle in f for f in self.frames)


def capture_or_skip(test):
    try:
        return Capture()
    except (PermissionError, OSError, AttributeError) as e:
        test.skipTest("cannot capture loopback traffic (AF_PACKET raw socket needs root): %s" % e)


class SecurityTest(unittest.TestCase):
    def setUp(self):
        self.lease = DomainLease()
        self.tmp = tempfile.mkdtemp(prefix="veer-security-")
        self.procs = []
        self.base_env = {k: v for k, v in self.lease.env.items() if k not in SECURITY_VARS}
        self.keystore = os.path.join(self.tmp, "keystore")
        self.foreign = os.path.join(self.tmp, "foreign_keystore")
        self.make(["create-keystore", self.keystore])
        for enclave in ("/veer/talker", "/veer/listener", "/veer/teleop"):
            self.make(["create-enclave", self.keystore, enclave])
        policy = os.path.join(self.tmp, "teleop_policy.xml")
        with open(policy, "w") as f:
            f.write(TELEOP_POLICY)
        self.make(["create-permission", self.keystore, "/veer/teleop", policy])
        # Another keystore, another CA: same enclave names, no trust between the two.
        self.make(["create-keystore", self.foreign])
        self.make(["create-enclave", self.foreign, "/veer/listener"])

    def tearDown(self):
        for p, _ in self.procs:
            if p.poll() is None:
                p.send_signal(2)
        for p, f in self.procs:
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
            f.close()
        self.lease.release()
        shutil.rmtree(self.tmp, ignore_errors=True)

    # ---- helpers

    def make(self, args):
        r = veer(["security"] + args, self.base_env, timeout=60)
        self.assertEqual(r.returncode, 0, "veer security %s: %s%s" % (args, r.stdout, r.stderr))

    def env(self, enclave=None, keystore=None, strategy="Enforce"):
        """The environment of a secured process in `enclave`, or unsecured when None."""
        e = dict(self.base_env)
        if enclave is not None:
            e.update(ROS_SECURITY_ENABLE="true", ROS_SECURITY_STRATEGY=strategy,
                     ROS_SECURITY_KEYSTORE=keystore or self.keystore,
                     ROS_SECURITY_ENCLAVE_OVERRIDE=enclave)
        return e

    def spawn(self, name, args, env):
        """Starts `veer ARGS` with stdout+stderr in a file; returns (process, path)."""
        path = os.path.join(self.tmp, name + ".log")
        f = open(path, "w")
        p = subprocess.Popen(["veer"] + args, env=env, stdout=f, stderr=subprocess.STDOUT,
                             text=True)
        self.procs.append((p, f))
        return p, path

    @staticmethod
    def read(path):
        with open(path, errors="replace") as f:
            return f.read()

    def nodes(self, env):
        r = veer(["node", "list", "--wait", "3"], env, timeout=60)
        return r.stdout.split()

    def talker(self, env, name="talker"):
        return self.spawn(name, ["run", "veer_runtime", "veer_demo::Talker", "-p", "rate_hz:=10.0"],
                          env)

    def listener(self, env, name, node_name="listener"):
        return self.spawn(name, ["run", "veer_runtime", "veer_demo::Listener", "--name",
                                 node_name], env)

    # ---- tests

    def test_keystore_has_the_sros2_layout_and_verifies(self):
        ks = self.keystore
        for rel in ("public/identity_ca.cert.pem", "public/permissions_ca.cert.pem",
                    "private/identity_ca.key.pem", "private/permissions_ca.key.pem",
                    "enclaves/governance.xml", "enclaves/governance.p7s"):
            self.assertTrue(os.path.isfile(os.path.join(ks, rel)), rel)
        enclave = os.path.join(ks, "enclaves", "veer", "talker")
        for f in ("cert.pem", "key.pem", "governance.p7s", "permissions.p7s",
                  "identity_ca.cert.pem", "permissions_ca.cert.pem", "permissions.xml"):
            self.assertTrue(os.path.isfile(os.path.join(enclave, f)), f)
        perm_ca = os.path.join(ks, "public", "permissions_ca.cert.pem")
        id_ca = os.path.join(ks, "public", "identity_ca.cert.pem")
        for signed in (os.path.join(ks, "enclaves", "governance.p7s"),
                       os.path.join(enclave, "permissions.p7s")):
            r = subprocess.run(["openssl", "smime", "-verify", "-text", "-in", signed,
                                "-CAfile", perm_ca], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("<dds", r.stdout)
        # Not signed by the identity CA: a distinct CA.
        r = subprocess.run(["openssl", "smime", "-verify", "-in", os.path.join(
            enclave, "permissions.p7s"), "-CAfile", id_ca], capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        r = subprocess.run(["openssl", "verify", "-CAfile", id_ca,
                            os.path.join(enclave, "cert.pem")], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        r = subprocess.run(["openssl", "x509", "-in", os.path.join(enclave, "cert.pem"),
                            "-noout", "-subject"], capture_output=True, text=True)
        self.assertIn("/veer/talker", r.stdout)
        with open(os.path.join(ks, "enclaves", "governance.xml")) as f:
            self.assertIn("<id>%d</id>" % self.lease.id, f.read())
        with open(os.path.join(ks, "enclaves", "veer", "teleop", "permissions.xml")) as f:
            teleop = f.read()
        self.assertIn("<subject_name>CN=/veer/teleop</subject_name>", teleop)
        self.assertIn("<topic>rt/chatter</topic>", teleop)
        self.assertIn("<topic>rq/*Request</topic>", teleop)
        self.assertIn("<topic>rr/*Reply</topic>", teleop)
        self.assertIn("<topic>ros_discovery_info</topic>", teleop)
        self.assertNotIn("cmd_vel", teleop)


    def test_a_keystore_shaped_by_ros2_security_works_unchanged(self):
        sros2 = os.path.join(self.tmp, "sros2_keystore")
        make_sros2_shaped_keystore(sros2, self.lease.id, ["/talker", "/listener"])
        # `veer security create-enclave` into it works through its links too.
        self.make(["create-enclave", sros2, "/veer/extra"])
        self.talker(self.env("/talker", keystore=sros2))
        _, heard = self.listener(self.env("/listener", keystore=sros2), "sros2_listener")
        _, extra = self.listener(self.env("/veer/extra", keystore=sros2), "extra_listener",
                                 "extra")
        for log in (heard, extra):
            self.assertTrue(wait_for(lambda: "I heard: [Hello World" in self.read(log), 30),
                            self.read(log))
        # ...and it is another CA than the test's keystore: no exchange across the two.
        _, other = self.listener(self.env("/veer/listener"), "other_listener", "other")
        time.sleep(5)
        self.assertNotIn("I heard", self.read(other))

    def test_secured_pair_communicates_and_strangers_get_nothing(self):
        secured_talker = self.env("/veer/talker")
        self.talker(secured_talker)
        _, ok = self.listener(self.env("/veer/listener"), "listener_ok")
        self.assertTrue(wait_for(lambda: "I heard: [Hello World" in self.read(ok), 30),
                        "secured listener heard nothing:\n" + self.read(ok))
        # The graph is seen through the secured (encrypted) discovery too.
        self.assertTrue(wait_for(lambda: "/talker" in self.nodes(self.env("/veer/listener")),
                                 40, period=0.5))
        # No credentials; a certificate from another CA.
        _, plain = self.listener(self.env(None), "listener_plain", "intruder")
        _, foreign = self.listener(self.env("/veer/listener", keystore=self.foreign),
                                   "listener_foreign", "intruder")
        # Each intruder side first sees its own kind (the tool works there; between two
        # participants of the foreign CA the handshake can take a while on a loaded machine)...
        seen_plain, seen_foreign = set(), set()
        for seen, env in ((seen_plain, self.env(None)),
                          (seen_foreign, self.env("/veer/listener", keystore=self.foreign))):
            def sees_intruder(seen=seen, env=env):
                seen.update(self.nodes(env))
                return "/intruder" in seen
            wait_for(sees_intruder, 60, period=0.5)
        # ...then, for 8 s more, never the secured pair.
        heard_before = self.read(ok).count("I heard")
        deadline = time.monotonic() + 8
        while time.monotonic() < deadline:
            seen_plain.update(self.nodes(self.env(None)))
            seen_foreign.update(self.nodes(self.env("/veer/listener", keystore=self.foreign)))
        # Meanwhile the secured listener kept hearing: the talker was there all along.
        self.assertGreater(self.read(ok).count("I heard"), heard_before + 20)
        for who, seen in (("without credentials", seen_plain), ("foreign CA", seen_foreign)):
            self.assertNotIn("/talker", seen, who)
            self.assertNotIn("/listener", seen, who)
            # ...while it does see its own kind: the tool works on that side.
            self.assertIn("/intruder", seen, who)
        # The intruders' own /chatter subscriptions are all they see of /chatter: no publisher.
        for env in (self.env(None), self.env("/veer/listener", keystore=self.foreign)):
            r = veer(["topic", "info", "/chatter", "--wait", "3"], env)
            self.assertIn("Publisher count: 0", r.stdout, r.stdout + r.stderr)
            self.assertIn("Subscription count: 1", r.stdout, r.stdout + r.stderr)
        # Control: a participant of the keystore does see the talker's publisher (retried: the
        # handshake can outlast the CLI's settle time on a loaded machine).
        self.assertTrue(wait_for(lambda: "Publisher count: 1" in veer(
            ["topic", "info", "/chatter", "--wait", "3"], self.env("/veer/listener")).stdout,
            40, period=0.5))
        self.assertNotIn("I heard", self.read(plain))
        self.assertNotIn("I heard", self.read(foreign))

    def test_enclave_without_publish_permission_cannot_publish_cmd_vel(self):
        listener = self.env("/veer/listener")
        _, cmd = self.spawn("echo_cmd_vel", ["topic", "echo", "/cmd_vel",
                                             "geometry_msgs/msg/Twist"], listener)
        _, chat = self.spawn("echo_chatter", ["topic", "echo", "/chatter",
                                              "std_msgs/msg/String"], listener)
        time.sleep(1.0)
        teleop = self.env("/veer/teleop")
        denied = veer(["topic", "pub", "/cmd_vel", "geometry_msgs/msg/Twist",
                       "{linear: {x: 0.731}}", "-r", "10", "-t", "30"], teleop, timeout=60)
        self.assertNotEqual(denied.returncode, 0, denied.stdout + denied.stderr)
        self.assertIn("cmd_vel", denied.stderr)
        # The same enclave may publish what its policy allows.
        allowed = veer(["topic", "pub", "/chatter", "std_msgs/msg/String", "{data: from_teleop}",
                        "-r", "10", "-t", "30"], teleop, timeout=60)
        self.assertEqual(allowed.returncode, 0, allowed.stderr)
        self.assertTrue(wait_for(lambda: "from_teleop" in self.read(chat), 20), self.read(chat))
        # And the /cmd_vel listener does hear an enclave that has the permission.
        veer(["topic", "pub", "/cmd_vel", "geometry_msgs/msg/Twist", "{linear: {x: 0.5}}",
              "-r", "10", "-t", "30"], self.env("/veer/talker"), timeout=60)
        self.assertTrue(wait_for(lambda: "x: 0.5" in self.read(cmd), 20), self.read(cmd))
        self.assertNotIn("0.731", self.read(cmd))

    def test_traffic_on_the_wire_is_encrypted(self):
        cap = capture_or_skip(self)
        try:
            secret = "veer-secret-" + uuid.uuid4().hex
            _, echo = self.spawn("echo_secure", ["topic", "echo", "/chatter",
                                                 "std_msgs/msg/String"], self.env("/veer/listener"))
            pub, _ = self.spawn("pub_secure", ["topic", "pub", "/chatter", "std_msgs/msg/String",
                                               "{data: %s}" % secret, "-r", "10"],
                                self.env("/veer/talker"))
            self.assertTrue(wait_for(lambda: self.read(echo).count(secret) >= 5, 30),
                            "secured echo did not receive:\n" + self.read(echo))
            pub.send_signal(2)
            pub.wait(timeout=15)
            secure_frames = cap.udp_frames
            self.assertGreater(secure_frames, 10)
            self.assertFalse(cap.contains(secret.encode()),
                             "the secret is in clear on the wire of a secured run")
            # Control: the same unsecured is in clear (the capture does see the payloads).
            plain_secret = "veer-plain-" + uuid.uuid4().hex
            _, echo2 = self.spawn("echo_plain", ["topic", "echo", "/chatter",
                                                 "std_msgs/msg/String"], self.env(None))
            self.spawn("pub_plain", ["topic", "pub", "/chatter", "std_msgs/msg/String",
                                     "{data: %s}" % plain_secret, "-r", "10"], self.env(None))
            self.assertTrue(wait_for(lambda: plain_secret in self.read(echo2), 30))
            self.assertTrue(wait_for(lambda: cap.contains(plain_secret.encode()), 10),
                            "the unsecured control's payload is not in the capture")
        finally:
            cap.stop()

    def test_enforce_without_keystore_refuses_permissive_warns(self):
        missing = os.path.join(self.tmp, "no_such_keystore")
        r = veer(["run", "veer_runtime", "veer_demo::Talker"],
                 dict(self.env("/veer/talker"), ROS_SECURITY_KEYSTORE=missing), timeout=30)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("SECURITY ERROR", r.stderr)
        self.assertIn(os.path.join(missing, "enclaves", "veer", "talker"), r.stderr)
        self.assertIn("Enforce", r.stderr)
        self.assertNotIn("Publishing", r.stdout)
        # An incomplete enclave: the missing file is named.
        key = os.path.join(self.keystore, "enclaves", "veer", "talker", "key.pem")
        os.rename(key, key + ".moved")
        r = veer(["run", "veer_runtime", "veer_demo::Talker"], self.env("/veer/talker"),
                 timeout=30)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("missing " + key, r.stderr)
        # Enabled with no keystore at all.
        e = self.env("/veer/talker")
        del e["ROS_SECURITY_KEYSTORE"]
        r = veer(["run", "veer_runtime", "veer_demo::Talker"], e, timeout=30)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("ROS_SECURITY_KEYSTORE is not set", r.stderr)
        # Permissive: runs unsecured, with a warning; an unsecured listener hears it.
        _, plain = self.listener(self.env(None), "listener_plain")
        _, perm = self.talker(dict(self.env("/veer/talker", strategy="Permissive"),
                                   ROS_SECURITY_KEYSTORE=missing), "talker_permissive")
        self.assertTrue(wait_for(lambda: "I heard" in self.read(plain), 30), self.read(perm))
        self.assertIn("SECURITY WARNING", self.read(perm))
        self.assertIn("WITHOUT security", self.read(perm))

    def test_secured_launch_reaches_paper_case1_goal(self):
        world = os.path.join(REPO, "..", "shared", "data", "scenarios", "paper_case1.yaml")
        if not os.path.isfile(world):
            self.skipTest("the shared scenario %s is absent" % world)
        self.make(["create-enclave", self.keystore, "/veer/robot"])
        self.spawn("paper_case1", ["launch", os.path.join(REPO, "launch-scripts",
                                                          "paper_case1.launch.yaml"),
                                   "world:=" + world, "bridge_port:=0"], self.env("/veer/robot"))
        operator = self.env("/veer/listener")
        _, status = self.spawn("status", ["topic", "echo", "/sim/status",
                                          "veer_msgs/msg/SimulationStatus", "--no-arr",
                                          "--qos-durability", "transient_local",
                                          "--qos-reliability", "reliable"], operator)

        def position():
            r = veer(["topic", "echo", "/odom", "nav_msgs/msg/Odometry", "--once", "--no-arr",
                      "--timeout", "60"], operator, timeout=90)
            m = re.search(r"position:\s+x: (\S+)\s+y: (\S+)", r.stdout)
            self.assertIsNotNone(m, r.stdout + r.stderr)
            return float(m.group(1)), float(m.group(2))

        # The simulator runs (and would obey /cmd_vel) before any goal; the enclave without a
        # /cmd_vel grant cannot move it.
        start = position()
        denied = veer(["topic", "pub", "/cmd_vel", "geometry_msgs/msg/Twist",
                       "{linear: {x: 0.5}}", "-r", "10", "-t", "20"], self.env("/veer/teleop"),
                      timeout=60)
        self.assertNotEqual(denied.returncode, 0, denied.stdout + denied.stderr)
        after = position()
        self.assertAlmostEqual(after[0], start[0], delta=0.01)
        self.assertAlmostEqual(after[1], start[1], delta=0.01)
        r = veer(["topic", "pub", "/goal_pose", "geometry_msgs/msg/PoseStamped",
                  "{header: {frame_id: map}, pose: {position: {x: 9.0, y: 3.0}, "
                  "orientation: {w: 1.0}}}", "--once", "-w", "1", "--max-wait-time-secs", "90"],
                 operator, timeout=150)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("no subscription matched", r.stderr)

        def ended():
            return [int(o) for o in re.findall(r"outcome: (\d+)", self.read(status)) if o != "0"]
        self.assertTrue(wait_for(lambda: ended(), 180, period=0.5),
                        "the secured run did not end:\n" + self.read(status)[-2000:])
        self.assertEqual(ended()[0], 1, "not succeeded:\n" + self.read(status)[-2000:])
        self.assertIn("the robot reached the goal",
                      self.read(os.path.join(self.tmp, "paper_case1.log")))


if __name__ == "__main__":
    unittest.main()

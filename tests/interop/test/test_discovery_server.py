"""ROS_DISCOVERY_SERVER: two Veer processes find each other through `fastdds discovery`.

With ROS_DISCOVERY_SERVER set, Fast DDS makes each participant a discovery-server client: no
multicast, participants announced to the server only (as rmw_fastrtps does for ROS 2). The
negative control (the variable pointing at an address where no server runs) shows that
discovery then really goes through the server and not through multicast.
"""
import os
import unittest

import interop_support as s


def heard(proc):
    return "I heard" in proc.output()


class DiscoveryServer(unittest.TestCase):
    def setUp(self):
        self.argv0 = s.discovery_server_argv(0, "127.0.0.1", 1)
        if self.argv0 is None:
            self.skipTest("fastdds-tools (fastdds discovery) is not installed")
        self.lease = s.DomainLease()
        self.addCleanup(self.lease.release)
        self.port = 21000 + self.lease.id  # one port per leased domain
        self.env = dict(os.environ, ROS_DOMAIN_ID=str(self.lease.id),
                        ROS_DISCOVERY_SERVER="127.0.0.1:%d" % self.port)
        for k in ("ROS_AUTOMATIC_DISCOVERY_RANGE", "ROS_STATIC_PEERS", "ROS_LOCALHOST_ONLY"):
            self.env.pop(k, None)

    def start(self, argv, env=None):
        p = s.Proc(argv, env or self.env)
        self.addCleanup(p.stop)
        return p

    def talker_and_listener(self):
        talker = self.start(["veer", "run", "veer_runtime", "veer_demo::Talker",
                             "-p", "rate_hz:=5.0"])
        listener = self.start(["veer", "run", "veer_runtime", "veer_demo::Listener"])
        return talker, listener

    def wait(self, predicate, timeout):
        return s.wait_until(predicate, timeout)

    def test_talker_and_listener_meet_through_the_server(self):
        server = self.start(s.discovery_server_argv(0, "127.0.0.1", self.port))
        self.assertTrue(self.wait(lambda: "Server is running" in server.output(), 30),
                        server.output())
        talker, listener = self.talker_and_listener()
        self.assertTrue(self.wait(lambda: heard(listener), 60),
                        "the listener heard nothing:\n" + listener.output()[-2000:])
        # The graph (ros_discovery_info) goes through the server too.
        r = s.run(["veer", "node", "list"], self.env, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("/talker", r.stdout.split())
        self.assertIn("/listener", r.stdout.split())
        self.assertTrue(talker.alive() and listener.alive())

    def test_without_a_server_there_is_no_discovery(self):
        # Nothing listens on this port; multicast is off in client mode, so the two must not
        # meet. (A negative control: it waits the whole window.)
        talker, listener = self.talker_and_listener()
        self.assertFalse(self.wait(lambda: heard(listener), 10), listener.output()[-2000:])
        self.assertTrue(talker.alive() and listener.alive(),
                        talker.output()[-1000:] + listener.output()[-1000:])


if __name__ == "__main__":
    unittest.main()

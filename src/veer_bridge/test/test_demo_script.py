"""scripts/demo.sh, as installed and built (--no-build): --headless runs the paper's case 2 in
lockstep to exit 0 and a report; the live demo prints the view's URL, the bridge serves the page
there and the WebSocket handshake with foxglove.websocket.v1, the run is recorded, and SIGINT
stops every process the script started within 2 s, leaving none behind and a bag that opens. Needs the shared world beside the repository (skipped,
saying so, when absent)."""
import json
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest
import urllib.request

REPO = os.environ.get("VEER_REPO_ROOT", os.path.join(os.path.dirname(__file__), "..", "..", ".."))
DEMO = os.path.join(REPO, "scripts", "demo.sh")
WORLD = os.path.join(REPO, "..", "shared", "data", "scenarios", "paper_case2.yaml")

sys.path.insert(0, os.path.join(REPO, "tests", "cli"))
from veer_test_support import DomainLease  # noqa: E402


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def descendants(pid):
    """Every live process below `pid`, from /proc's parent links."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                stat = f.read()
        except OSError:
            continue
        ppid = int(stat.rsplit(")", 1)[1].split()[1])
        children.setdefault(ppid, []).append(int(entry))
    out, todo = [], [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            out.append(c)
            todo.append(c)
    return out


def alive(pid):
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def cmdline(pid):
    try:
        with open("/proc/%d/cmdline" % pid) as f:
            return f.read().replace("\0", " ")
    except OSError:
        return ""


def websocket_handshake(port):
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\n"
                   "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                   "Sec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: foxglove.websocket.v1"
                   "\r\n\r\n").encode())
        return s.recv(4096).decode(errors="replace")


@unittest.skipUnless(os.path.isfile(WORLD), "the shared world %s is absent" % WORLD)
class DemoScript(unittest.TestCase):
    def setUp(self):
        self.lease = DomainLease()
        self.addCleanup(self.lease.release)
        self.out = tempfile.mkdtemp(prefix="veer-demo-")

    def test_headless_ends_with_a_report(self):
        r = subprocess.run([DEMO, "--no-build", "--headless", "--out", self.out],
                           env=self.lease.env, capture_output=True, text=True, timeout=900)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        with open(os.path.join(self.out, "result.json")) as f:
            result = json.load(f)
        self.assertEqual(result["mode"], "lockstep")
        self.assertEqual(result["outcome"], "succeeded")
        self.assertIn("Outcome: succeeded", r.stdout)
        report = re.search(r"^Report: (.+)$", r.stdout, re.M)
        self.assertIsNotNone(report, r.stdout)
        self.assertTrue(os.path.isfile(report.group(1)), report.group(1))

    def test_live_serves_the_view_and_stops_cleanly_on_sigint(self):
        port = free_port()
        demo = subprocess.Popen([DEMO, "--no-build", "--port", str(port), "--out", self.out],
                                env=self.lease.env, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, start_new_session=True)
        self.addCleanup(lambda: demo.poll() is None and os.killpg(demo.pid, signal.SIGKILL))
        self.addCleanup(demo.stdout.close)
        lines = []
        deadline = time.monotonic() + 120
        url = None
        while time.monotonic() < deadline and url is None:
            line = demo.stdout.readline()
            if not line:
                break
            lines.append(line)
            m = re.search(r"(http://127\.0\.0\.1:(\d+)/)", line)
            if m:
                url = m.group(1)
        self.assertEqual(url, "http://127.0.0.1:%d/" % port, "".join(lines))
        with urllib.request.urlopen(url, timeout=10) as page:
            self.assertEqual(page.status, 200)
            self.assertIn("<title>Veer", page.read().decode())
        answer = websocket_handshake(port)
        self.assertIn("101", answer.splitlines()[0], answer)
        self.assertIn("foxglove.websocket.v1", answer)
        # The run is under way: the stack's process is up.
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not any(
                "scenario" in cmdline(p) for p in descendants(demo.pid)):
            time.sleep(0.02)
        self.assertTrue(any("scenario" in cmdline(p) for p in descendants(demo.pid)))
        # ... and recorded: the bag has its first chunk (the chunk record names "zstd").
        bag_file = os.path.join(self.out, "bag", "bag_0.mcap")

        def recorded():
            try:
                with open(bag_file, "rb") as f:
                    return b"zstd" in f.read()
            except OSError:
                return False
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not recorded():
            time.sleep(0.05)
        self.assertTrue(recorded(), "no chunk in " + bag_file)
        started = descendants(demo.pid)
        self.assertGreaterEqual(len(started), 2)
        t0 = time.monotonic()
        os.kill(demo.pid, signal.SIGINT)
        while time.monotonic() - t0 < 10 and (demo.poll() is None or
                                              any(alive(p) for p in started)):
            time.sleep(0.02)
        elapsed = time.monotonic() - t0
        left = ["%d %s" % (p, cmdline(p)) for p in started if alive(p)]
        self.assertEqual(left, [], "processes left %.2f s after SIGINT" % elapsed)
        self.assertIsNotNone(demo.poll())
        self.assertLessEqual(elapsed, 2.0, "stopping took %.2f s" % elapsed)
        # The recording of the run so far.
        bag = os.path.join(self.out, "bag")
        self.assertTrue(any(f.endswith(".mcap") for f in os.listdir(bag)), os.listdir(bag))
        info = subprocess.run(["veer", "bag", "info", bag], env=self.lease.env,
                              capture_output=True, text=True, timeout=60)
        self.assertEqual(info.returncode, 0, info.stdout + info.stderr)
        messages = re.search(r"^Messages: +(\d+)$", info.stdout, re.M)
        self.assertIsNotNone(messages, info.stdout)
        self.assertGreater(int(messages.group(1)), 0, info.stdout)


if __name__ == "__main__":
    unittest.main()

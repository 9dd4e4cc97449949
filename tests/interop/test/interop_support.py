"""Helpers of the interop tests: a DDS domain of one's own, processes, the Cyclone probe."""
import json
import os
import queue
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.environ.get("VEER_REPO_ROOT", os.path.join(HERE, "..", "..", "..")))
SHARED = os.path.abspath(os.path.join(REPO, "..", "shared"))
PROBE = os.environ.get("VEER_CYCLONE_PROBE", "")
LAUNCH_DIR = os.path.join(HERE, "..", "launch")

sys.path.insert(0, os.path.join(REPO, "tests", "cli"))
from veer_test_support import DomainLease as _CliDomainLease  # noqa: E402


def probe_missing():
    """Why the Cyclone probe cannot run, or None."""
    if not PROBE:
        return ("Cyclone DDS is not installed (apt-get install cyclonedds-dev cyclonedds-tools), "
                "so veer_cyclone_probe was not built")
    if not os.path.exists(PROBE):
        return "veer_cyclone_probe not found at %s" % PROBE
    return None


def DomainLease():
    """A domain id in 150..230 (tests/cli's DomainLease: the same lock files as
    veer_runtime/testing.hpp, so concurrent test runs never share a domain)."""
    return _CliDomainLease(lowest=150, count=81)


def localhost_env(domain):
    """Veer in LOCALHOST mode and Cyclone configured the same way: loopback only, no
    multicast, unicast discovery to 127.0.0.1 for participant indices 0..31 (Jazzy's
    LOCALHOST mode, ros2-interop.md section 8)."""
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    env.pop("ROS_DISCOVERY_SERVER", None)
    env.pop("ROS_STATIC_PEERS", None)
    env.pop("ROS_LOCALHOST_ONLY", None)
    env["CYCLONEDDS_URI"] = (
        '<CycloneDDS><Domain Id="any"><General><Interfaces><NetworkInterface name="lo"/>'
        '</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>'
        '<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>31'
        '</MaxAutoParticipantIndex><Peers><Peer Address="127.0.0.1"/></Peers></Discovery>'
        '<Tracing><Verbosity>warning</Verbosity><OutputFile>stderr</OutputFile></Tracing>'
        '</Domain></CycloneDDS>')
    return env


class Proc:
    """A child process in its own process group; its stdout lines are collected by a thread
    (and decoded as JSON when they are JSON) so that tests can wait on them."""

    def __init__(self, argv, env, name=None):
        self.name = name or os.path.basename(argv[0])
        self.argv = argv
        self.p = subprocess.Popen(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  text=True, start_new_session=True)
        self.lines, self.err_lines = [], []
        self._q = queue.Queue()
        self._t = threading.Thread(target=self._read, args=(self.p.stdout, self.lines, True),
                                   daemon=True)
        self._te = threading.Thread(target=self._read, args=(self.p.stderr, self.err_lines, False),
                                    daemon=True)
        self._t.start()
        self._te.start()

    def _read(self, stream, store, to_queue):
        for line in stream:
            store.append(line)
            if to_queue:
                self._q.put(line)

    def objects(self):
        out = []
        for line in list(self.lines):
            try:
                out.append(json.loads(line))
            except ValueError:
                pass
        return out

    def wait_for(self, predicate, timeout):
        """Waits for a stdout line (a dict if it is JSON, else the text) satisfying predicate;
        returns it, or None at the deadline or when the process ended without one."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                line = self._q.get(timeout=0.2)
            except queue.Empty:
                if self.p.poll() is not None and self._q.empty() and not self._t.is_alive():
                    return None
                continue
            try:
                item = json.loads(line)
            except ValueError:
                item = line
            try:
                if predicate(item):
                    return item
            except (KeyError, TypeError, IndexError):
                pass
        return None

    def find(self, predicate, timeout):
        """Like wait_for, but also over the lines already read."""
        deadline = time.monotonic() + timeout
        while True:
            for o in self.objects():
                try:
                    if predicate(o):
                        return o
                except (KeyError, TypeError, IndexError):
                    pass
            if time.monotonic() >= deadline or not self._t.is_alive():
                return None
            time.sleep(0.1)

    def output(self):
        return "".join(self.lines) + "".join(self.err_lines)

    def alive(self):
        return self.p.poll() is None

    def kill(self, sig=signal.SIGKILL):
        try:
            os.killpg(self.p.pid, sig)
        except ProcessLookupError:
            pass

    def stop(self, timeout=20):
        if self.p.poll() is None:
            self.kill(signal.SIGINT)
            try:
                self.p.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                pass
        # Whatever is left of the group (launch children, a discovery server) goes too.
        self.kill(signal.SIGKILL)
        try:
            self.p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass
        self._t.join(timeout=5)
        self._te.join(timeout=5)
        for stream in (self.p.stdout, self.p.stderr):
            try:
                stream.close()
            except OSError:
                pass
        return self.p.returncode


def probe(args, env, timeout=30.0):
    """Runs veer_cyclone_probe to completion: (exit status, list of JSON objects, stderr)."""
    r = subprocess.run([PROBE, "--timeout", str(timeout)] + args, env=env, capture_output=True,
                       text=True, timeout=timeout + 30)
    objs = []
    for line in r.stdout.splitlines():
        try:
            objs.append(json.loads(line))
        except ValueError:
            pass
    return r.returncode, objs, r.stderr


def probe_stream(args, env, timeout=120.0):
    return Proc([PROBE, "--timeout", str(timeout)] + args, env, name="probe " + args[0])


def world_copy(directory, name="paper_case1", time_s=600):
    """The shared world with a longer time limit (a real-time run on a loaded machine, or one
    that stops on purpose, must not time out). Skips the test when the shared data is absent."""
    source = os.path.join(SHARED, "data", "scenarios", name + ".yaml")
    if not os.path.exists(source):
        import unittest
        raise unittest.SkipTest("no shared scenarios beside the repository (" + source + ")")
    with open(source) as f:
        text = f.read()
    import re
    text, n = re.subn(r"limits:\s*\{\s*time_s:\s*[0-9.]+\s*\}", "limits: {time_s: %d}" % time_s,
                      text)
    if n != 1:
        raise RuntimeError("no time limit found in the world file")
    path = os.path.join(directory, name + ".yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def launch_stack(cls, launch_file, tmp_prefix, args=(), env_of=None):
    """For a test class: a domain of its own (cls.lease, cls.env), a copy of the shared world
    in a scratch directory (cls.tmp) and `veer launch LAUNCH_FILE world:=COPY ARGS...` in that
    domain (cls.stack), with the environment `env_of(domain)` (localhost_env by default).
    Class cleanups stop the stack, remove the directory and release the domain, also when the
    set-up fails half way."""
    cls.lease = DomainLease()
    cls.addClassCleanup(cls.lease.release)
    cls.env = (env_of or localhost_env)(cls.lease.id)
    cls.tmp = tempfile.mkdtemp(prefix=tmp_prefix)
    cls.addClassCleanup(shutil.rmtree, cls.tmp, ignore_errors=True)
    world = world_copy(cls.tmp)
    cls.stack = Proc(["veer", "launch", launch_file, "world:=" + world, *args], cls.env,
                     name="veer launch")
    cls.addClassCleanup(cls.stack.stop)


def discovery_server_argv(server_id, address, port):
    """fast-discovery-server itself when it is on PATH (signals reach it; `fastdds discovery`
    is a Python wrapper around it), else the wrapper."""
    exe = shutil.which("fast-discovery-server")
    if exe:
        return [exe, "-i", str(server_id), "-l", address, "-p", str(port)]
    exe = shutil.which("fastdds")
    if exe:
        return [exe, "discovery", "-i", str(server_id), "-l", address, "-p", str(port)]
    return None


def wait_until(predicate, timeout, period=0.1):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(period)
    return bool(predicate())


def run(argv, env, timeout=60):
    return subprocess.run(argv, env=env, capture_output=True, text=True, timeout=timeout)

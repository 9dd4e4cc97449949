"""Helpers for system tests: a DDS domain of one's own and running veer processes."""
import fcntl
import os
import random
import subprocess
import tempfile
import time

REPO = os.environ.get("VEER_REPO_ROOT", os.path.join(os.path.dirname(__file__), "..", ".."))


class DomainLease:
    """Locks one DDS domain id in [lowest, lowest + count) (a lock file per id, as
    veer_runtime/testing.hpp does) for this test's processes."""

    def __init__(self, lowest=100, count=100):
        first = random.randrange(count)
        self.fd = None
        for i in range(count):
            domain = lowest + (first + i) % count
            path = os.path.join(tempfile.gettempdir(), "veer-test-domain-%d.lock" % domain)
            fd = os.open(path, os.O_CREAT | os.O_RDWR, 0o666)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                os.close(fd)
                continue
            self.fd, self.id = fd, domain
            break
        if self.fd is None:
            raise RuntimeError("no free DDS domain id")
        self.env = dict(os.environ, ROS_DOMAIN_ID=str(self.id),
                        ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")

    def release(self):
        if self.fd is not None:
            fcntl.flock(self.fd, fcntl.LOCK_UN)
            os.close(self.fd)
            self.fd = None


def veer(args, env, timeout=60, **kw):
    """Runs `veer ARGS` to completion; returns the CompletedProcess."""
    return subprocess.run(["veer"] + args, env=env, capture_output=True, text=True,
                          timeout=timeout, **kw)


def start(args, env):
    return subprocess.Popen(["veer"] + args, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def stop(proc, timeout=20):
    if proc.poll() is None:
        proc.send_signal(2)
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    return proc.stdout.read(), proc.stderr.read()


def wait_for(predicate, timeout=30.0, period=0.05):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(period)
    return predicate()

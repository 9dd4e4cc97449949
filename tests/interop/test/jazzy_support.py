"""The real ROS 2 Jazzy of ../shared/tools/ros2-jazzy for the interop tests: unpacked once into
build/ros2-jazzy (its README's way), and the environment its `ros2` and rclpy need."""
import fcntl
import os
import subprocess
import time
import unittest

import interop_support as s

TOOLS = os.path.join(s.SHARED, "tools", "ros2-jazzy")
DEST = os.path.join(s.REPO, "build", "ros2-jazzy")
SCRIPTS = os.path.join(s.HERE, "jazzy")
RMWS = ("rmw_fastrtps_cpp", "rmw_cyclonedds_cpp")

_env_sh = None
_envs = {}


def env_sh():
    """The path of env.sh; skips the test (saying why) when the archive is not there."""
    global _env_sh
    if _env_sh is None:
        unpack = os.path.join(TOOLS, "unpack.sh")
        if not os.path.exists(unpack):
            raise unittest.SkipTest("no ROS 2 Jazzy beside the repository (%s)" % unpack)
        # The Jazzy tests run side by side: one unpacks while the others wait, then find it
        # unpacked (unpack.sh's stamp) and leave it as it is.
        os.makedirs(os.path.dirname(DEST), exist_ok=True)
        with open(DEST + ".lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            r = subprocess.run([unpack, DEST], capture_output=True, text=True, timeout=600)
        if r.returncode != 0:
            raise unittest.SkipTest("unpacking ROS 2 Jazzy failed: " + r.stderr[-2000:])
        _env_sh = r.stdout.strip().splitlines()[-1]
    return _env_sh


def veer_env(domain):
    """The environment of a Veer process meeting Jazzy: `domain`, SUBNET discovery (the default of
    both). Jazzy does not find Veer's participants in LOCALHOST mode here (docs/ros2.md), so these
    tests use SUBNET on both sides."""
    e = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="SUBNET")
    for key in ("ROS_DISCOVERY_SERVER", "ROS_STATIC_PEERS", "ROS_LOCALHOST_ONLY",
                "CYCLONEDDS_URI", "FASTRTPS_DEFAULT_PROFILES_FILE"):
        e.pop(key, None)
    return e


def env(domain, rmw):
    """The environment of a Jazzy process on `rmw` in `domain` (as veer_env)."""
    key = (domain, rmw)
    if key not in _envs:
        base = dict(veer_env(domain), RMW_IMPLEMENTATION=rmw)
        r = subprocess.run(["bash", "-c", 'source "$1" && env -0', "bash", env_sh()], env=base,
                           capture_output=True, text=True, timeout=60, check=True)
        _envs[key] = dict(item.split("=", 1) for item in r.stdout.split("\0") if "=" in item)
    return _envs[key]


def stop_daemon(jenv):
    """`ros2 action list` and `info` start a ros2 daemon (they take no --no-daemon): stop it."""
    subprocess.run(["ros2", "daemon", "stop"], env=jenv, capture_output=True, timeout=60)


def ros2(args, jenv, timeout=90):
    """Runs the Jazzy `ros2` CLI to completion."""
    return subprocess.run(["ros2"] + args, env=jenv, capture_output=True, text=True,
                          timeout=timeout)


def ros2_until(args, jenv, done, timeout=60):
    """Runs `ros2 ARGS` again until done(stdout) or `timeout` seconds: discovery has no end
    marker, and a freshly started ros2 daemon's graph lacks nodes for a while (with rclpy's
    own servers too). Returns the last stdout."""
    deadline = time.monotonic() + timeout
    out = ""
    while True:
        out = ros2(args, jenv).stdout
        if done(out) or time.monotonic() > deadline:
            return out


def script(name):
    return os.path.join(SCRIPTS, name)


def launch_stack(cls, launch_file, tmp_prefix):
    """interop_support.launch_stack with the environment of veer_env."""
    s.launch_stack(cls, launch_file, tmp_prefix, env_of=veer_env)

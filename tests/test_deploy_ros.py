"""The ROS node against a real rosmaster (ROS 1 from Debian's packages; `scripts/install_ros.sh`).

Every test starts its own `rosmaster --core` on a free loopback port and runs the node, the sim bridge
and a probe as subprocesses with ROS_MASTER_URI / ROS_IP / ROS_HOSTNAME pointing at it; a fixture
terminates them all. Skipped only when rospy cannot be imported at all (CI installs it).
"""

from __future__ import annotations

import json
import math
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

DIST = "/usr/lib/python3/dist-packages"


def _ros_missing() -> str | None:
    check = (
        f"import sys; sys.path.append({DIST!r}); "
        "import rospy, rosgraph, std_msgs.msg, sensor_msgs.msg, nav_msgs.msg, geometry_msgs.msg"
    )
    r = subprocess.run([sys.executable, "-c", check], capture_output=True, text=True, timeout=60)
    if r.returncode:
        return f"rospy cannot be imported ({r.stderr.strip().splitlines()[-1:]}); run scripts/install_ros.sh"
    if not _which("rosmaster"):
        return "rosmaster is not on PATH; run scripts/install_ros.sh"
    return None


def _which(name):
    from shutil import which

    return which(name)


_MISSING = _ros_missing()
pytestmark = pytest.mark.skipif(_MISSING is not None, reason=_MISSING or "")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Ros:
    """A rosmaster on a free port and the processes started against it (all terminated at teardown)."""

    def __init__(self, tmp: Path):
        self.tmp = tmp
        self.port = _free_port()
        self.env = dict(
            os.environ,
            ROS_MASTER_URI=f"http://127.0.0.1:{self.port}",
            ROS_IP="127.0.0.1",
            ROS_HOSTNAME="127.0.0.1",
            ROS_HOME=str(tmp / "ros_home"),
            ROS_LOG_DIR=str(tmp / "ros_home" / "log"),
            PYTHONUNBUFFERED="1",
        )
        self.env.pop("ROS_NAMESPACE", None)
        self.procs: list[tuple[str, subprocess.Popen, Path]] = []
        self.start("master", ["rosmaster", "--core", "-p", str(self.port)])
        deadline = time.monotonic() + 15
        while True:
            try:
                socket.create_connection(("127.0.0.1", self.port), timeout=0.5).close()
                break
            except OSError:
                if time.monotonic() > deadline or self.procs[0][1].poll() is not None:
                    raise RuntimeError(f"rosmaster did not start: {self.log('master')}") from None
                time.sleep(0.05)

    def start(self, name: str, cmd: list[str]) -> subprocess.Popen:
        log = self.tmp / f"{name}.log"
        p = subprocess.Popen(
            cmd, env=self.env, stdout=open(log, "w"), stderr=subprocess.STDOUT, start_new_session=True
        )
        self.procs.append((name, p, log))
        return p

    def lognav(self, name: str, *args: str) -> subprocess.Popen:
        return self.start(name, [sys.executable, "-m", "lognav.cli", *args])

    def log(self, name: str) -> str:
        p = self.tmp / f"{name}.log"
        return p.read_text() if p.exists() else ""

    def logs(self) -> str:
        return "\n".join(f"--- {n} ---\n{self.log(n)[-3000:]}" for n, _, _ in self.procs)

    def wait(self, proc: subprocess.Popen, timeout: float, name: str) -> int:
        try:
            return proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            pytest.fail(f"{name} did not finish within {timeout} s\n{self.logs()}")

    def close(self) -> None:
        # SIGTERM: rospy shuts down cleanly on it (the node publishes a zero Twist), rosmaster exits; and
        # unlike SIGINT it is not ignored by children of a shell that runs the tests in the background
        for _, p, _ in reversed(self.procs):  # the master last
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for _, p, _ in reversed(self.procs):
            try:
                p.wait(timeout=5)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(timeout=5)


@pytest.fixture
def ros(tmp_path):
    r = Ros(tmp_path)
    try:
        yield r
    finally:
        r.close()


@pytest.fixture(scope="module")
def policy_onnx(tmp_path_factory):
    """An untrained log-map policy exported to ONNX: for the wiring (the shipped one drives below)."""
    import torch

    from lognav.deploy.export import export_onnx
    from lognav.policy import ActorCritic

    torch.manual_seed(0)
    path = tmp_path_factory.mktemp("ros_policy") / "logmap.onnx"
    export_onnx(ActorCritic("logmap", (48, 48), 3), path)
    return path


PROBE = r"""
import json, math, sys, time
sys.path.append(%(dist)r)
import rospy
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String

rospy.init_node("probe", disable_signals=True)
cmds, states = [], []
rospy.Subscriber("cmd_vel", Twist, lambda m: cmds.append((time.monotonic(), m.linear.x, m.angular.z)))
rospy.Subscriber("lognav_controller/state", String, lambda m: states.append((time.monotonic(), m.data)))
scan_pub = rospy.Publisher("scan", LaserScan, queue_size=1)
odom_pub = rospy.Publisher("odom", Odometry, queue_size=1)
goal_pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)

def scan():  # a 360-degree, 720-beam, 8 m sweep: a box ahead-left, inf (no return), NaN (invalid)
    s = LaserScan()
    s.header.frame_id = "laser"
    s.angle_min, s.angle_increment = -math.pi, 2 * math.pi / 720
    s.angle_max = s.angle_min + 719 * s.angle_increment
    s.range_min, s.range_max = 0.15, 8.0
    r = [float("inf")] * 720
    for j in range(390, 420):
        r[j] = 1.5
    for j in range(0, 720, 37):
        r[j] = float("nan")
    s.ranges = r
    return s

def odom():
    o = Odometry()
    o.header.frame_id = "odom"
    o.pose.pose.orientation.w = 1.0
    return o

def goal(x, y):
    g = PoseStamped()
    g.header.frame_id = "odom"
    g.pose.position.x, g.pose.position.y = x, y
    g.pose.orientation.w = 1.0
    goal_pub.publish(g)

deadline = time.monotonic() + 40
while time.monotonic() < deadline and not (cmds and scan_pub.get_num_connections()
                                           and odom_pub.get_num_connections()
                                           and goal_pub.get_num_connections()):
    time.sleep(0.05)
ready = bool(cmds)
phases = []
plan = [("no_goal", 1.0, True, None), ("driving", 1.5, True, (3.0, 0.5)), ("stale", 1.5, False, None),
        ("resume", 1.2, True, None), ("arrived", 1.0, True, (0.1, 0.05))]
for name, duration, send_scan, g in plan if ready else []:
    t0 = time.monotonic()
    phases.append((name, t0))
    if g is not None:
        goal(*g)
    while time.monotonic() - t0 < duration:
        if send_scan:
            scan_pub.publish(scan())
        odom_pub.publish(odom())
        time.sleep(0.1)
phases.append(("end", time.monotonic()))
params = rospy.get_param("/lognav_controller", {})
print(json.dumps({"ready": ready, "cmds": cmds, "states": states, "phases": phases, "params": params}),
      flush=True)
"""


def test_node_drives_stops_on_stale_scans_no_goal_and_arrival(ros, policy_onnx, tmp_path):
    """The node (ONNX policy) against a probe that plays a robot: zero Twists without a goal, Twists within
    the limits while scans flow, zero within the timeout once they stop, driving again when they resume,
    and zero once the goal is reached."""
    # the scan timeout as a private ROS param, the way a launch file sets it
    node = ros.lognav("node", "ros-node", "--policy", str(policy_onnx), "_scan_timeout:=0.4")
    probe_file = tmp_path / "probe.py"
    probe_file.write_text(PROBE % {"dist": DIST})
    probe = ros.start("probe", [sys.executable, str(probe_file)])
    ros.wait(probe, 60, "probe")
    assert node.poll() is None, ros.logs()
    lines = [ln for ln in ros.log("probe").splitlines() if ln.startswith("{")]
    assert lines, ros.logs()
    r = json.loads(lines[-1])
    assert r["ready"], ros.logs()
    t = {name: t0 for name, t0 in r["phases"]}
    cmds = r["cmds"]

    def within(a, b):
        return [(v, w) for tc, v, w in cmds if a <= tc < b]

    for _tc, v, w in cmds:  # every Twist within the limits
        assert 0.0 <= v <= 0.6 + 1e-6 and abs(w) <= 0.9 + 1e-6, (v, w)
    assert within(0, t["no_goal"]) and all(c == (0.0, 0.0) for c in within(0, t["driving"]))
    driving = within(t["driving"] + 0.5, t["stale"])
    assert len(driving) >= 5 and all(v > 0 for v, _ in driving), driving
    assert r["params"]["scan_timeout"] == 0.4 and r["params"]["policy"] == str(policy_onnx), r["params"]
    assert r["params"]["rate"] == 10.0 and r["params"]["odom_timeout"] == 0.5, r["params"]
    stale = within(t["stale"] + 0.4 + 0.3, t["resume"])  # scan timeout + margin
    assert len(stale) >= 3 and all(c == (0.0, 0.0) for c in stale), stale
    resumed = within(t["resume"] + 0.5, t["arrived"])
    assert resumed and all(v > 0 for v, _ in resumed), resumed
    arrived = within(t["arrived"] + 0.4, t["end"])
    assert arrived and all(c == (0.0, 0.0) for c in arrived), arrived
    seen = [s for _, s in r["states"]]
    for s in ("no_goal", "driving", "stale_scan", "arrived"):
        assert s in seen, seen


def _sim_result(ros, sim, timeout):
    ros.wait(sim, timeout, "ros-sim")
    lines = [ln for ln in ros.log("sim").splitlines() if ln.startswith("{")]
    assert lines, ros.logs()
    return json.loads(lines[-1])


def test_policy_node_drives_the_simulated_robot(ros, policy_onnx):
    """Wiring through real topics with the ONNX policy: the sim's 360-degree scans reach the node, its
    Twists reach the sim (within the limits) and move the robot."""
    node = ros.lognav("node", "ros-node", "--policy", str(policy_onnx))
    sim = ros.lognav("sim", "ros-sim", "--scenario", "real_static", "--lidar", "360", "--max-time", "2.0")
    r = _sim_result(ros, sim, 60)
    assert node.poll() is None, ros.logs()
    rob = r["robots"][0]
    assert r["reason"] in ("max_time", "done"), r
    assert rob["commands"] >= 10, r
    assert 0.0 <= rob["v_range"][0] and rob["v_range"][1] <= 0.6 and rob["v_range"][1] > 0.05, r
    assert -0.9 <= rob["w_range"][0] and rob["w_range"][1] <= 0.9, r
    assert rob["path_length"] > 0.1, r


SHIPPED_COMB2 = Path(__file__).parents[1] / "models" / "logmap-comb2.onnx"


@pytest.mark.parametrize("policy", [str(SHIPPED_COMB2), "reactive"], ids=["shipped-logmap-comb2", "reactive"])
def test_node_drives_the_simulated_robot_to_its_goal(ros, policy):
    """End to end through ROS in real_static: the sim publishes a 360-degree 8 m scan, odometry and the
    goal; the node (the shipped Comb2 log-map policy, the one the paper deploys, and the scripted reactive
    controller behind the same interface) drives the robot to its goal without a collision."""
    node = ros.lognav("node", "ros-node", "--policy", policy)
    sim = ros.lognav("sim", "ros-sim", "--scenario", "real_static", "--lidar", "360", "--max-time", "35")
    r = _sim_result(ros, sim, 70)
    assert node.poll() is None, ros.logs()
    rob = r["robots"][0]
    assert rob["arrived"] and not rob["collided"], (r, ros.logs())
    assert rob["goal_distance"] <= 0.3 and r["t"] < 30, r
    assert 0.0 <= rob["v_range"][0] and rob["v_range"][1] <= 0.6 and abs(rob["w_range"][0]) <= 0.9, r
    assert math.isfinite(r["wall_s"])

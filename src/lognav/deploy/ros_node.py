"""`lognav ros-node`: the controller as a ROS 1 (rospy) node.

Topics (relative names: they resolve in the node's namespace, ``/scan`` etc. at the root; remap them
the ROS way, ``scan:=/base_scan``, or set ``ROS_NAMESPACE=/robot_1`` for one node per robot):

* subscribes ``scan`` (sensor_msgs/LaserScan, any field of view / beam count, REP 117 readings),
  ``odom`` (nav_msgs/Odometry: the robot's pose in the odom frame), ``move_base_simple/goal``
  (geometry_msgs/PoseStamped, in the odom frame: what RViz's "2D Nav Goal" publishes);
* publishes ``cmd_vel`` (geometry_msgs/Twist: linear.x = v, angular.z = w) at ``~rate`` Hz, zero when
  stopped, and ``~state`` (std_msgs/String, latched, on change): ``no_goal``, ``no_scan``,
  ``stale_scan``, ``no_odom``, ``stale_odom``, ``goal_frame``, ``driving``, ``arrived`` (and ``error``
  when the controller raised on a malformed message: zero, logged).

The robot is stopped (a zero Twist every tick) when no goal has been given, when the last scan arrived
more than ``~scan_timeout`` s ago (or none has), when odometry is missing or older than
``~odom_timeout``, when the goal's frame is not the odometry's frame (no tf here: the goal must be in
odom), and once the goal is reached (within ``~goal_tolerance``; latched until a new goal). Whenever it
starts driving again the frame history restarts from the current scan (as at an episode start). The
node computes one command per tick from the newest scan: run it at the policy's control rate (10 Hz =
1 / dt of training, the default) whatever the lidar's rate; the frame history counts ticks, so a policy
with ``frame_stride`` s stacks frames s ticks apart, as in training. Freshness is judged by arrival time
(``rospy.get_time()``), not the header stamp, so a lidar host with a skewed clock does not stop the robot.

Parameters (private ROS params; a command-line flag, when given, wins and is written back):
``~policy`` (required: an ``.onnx`` export, or ``reactive`` / ``goal-seek``), ``~rate`` (10), ``~scan_timeout``
(0.5 s), ``~odom_timeout`` (0.5 s), ``~goal_tolerance`` (policy metadata, 0.3 m), ``~lidar_yaw``
(0 rad: the lidar's mounting yaw relative to the base, added to the scan's angles), ``~max_v`` /
``~max_w`` (optional clamps below the policy's limits), ``~threads`` (1: ONNX Runtime threads),
``~guard`` (true: every command, after the clamps, passes `lognav.sim.guard.guard_commands`, which keeps
w and lowers v so that the goal is never inside the robot's tightest turning circle and where the next
``~guard_horizon`` s (0.4) of the arc would bring the robot within ``~guard_margin`` m (0.02) of a scan
return; ``--no-guard`` / ``_guard:=false`` sends the policy's command as it is). Without ``~guard_accel``
the guard assumes the base reaches a lower speed within a control period. ``~guard_accel`` ``[a_v, a_w]``
(m/s^2, rad/s^2, the base's acceleration limits) makes it check each command as the base will run it from
the odometry's measured (v, w): one step towards the command, then braking to a stop. In our simulator
with a slow base the guard still kept the robots off walls and obstacles, but not off each other
(benchmarks/results/session25-guard/, "acceleration limits").
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass

from lognav.deploy.controller import ScanController, make_controller
from lognav.deploy.errors import DeployError
from lognav.sim.guard import HORIZON, MARGIN, guard_command

STATES = (
    "no_goal",
    "no_scan",
    "stale_scan",
    "no_odom",
    "stale_odom",
    "goal_frame",
    "driving",
    "arrived",
    "error",
)


@dataclass
class NodeParams:
    policy: str = ""
    rate: float = 10.0
    scan_timeout: float = 0.5
    odom_timeout: float = 0.5
    goal_tolerance: float | None = None
    lidar_yaw: float = 0.0
    max_v: float | None = None
    max_w: float | None = None
    threads: int = 1
    guard: bool = True
    guard_margin: float = MARGIN
    guard_horizon: float = HORIZON
    guard_accel: tuple[float, float] | None = None


PARAM_NAMES = tuple(NodeParams.__dataclass_fields__)


class NavCore:
    """The node's logic without ROS: feed it scans, odometry and goals with their arrival times, call
    `tick(t)` at the control rate, publish what it returns. Thread-safe (one lock)."""

    def __init__(self, controller: ScanController, params: NodeParams):
        self.ctl = controller
        self.p = params
        self._lock = threading.Lock()
        self._scan = None  # (ranges, angle_min, angle_increment, range_min, range_max, frame_id)
        self._scan_t = None
        self._pose = None  # (x, y, yaw)
        self._velocity = (0.0, 0.0)  # measured (v, w) from odometry
        self._odom_t = None
        self._odom_frame = ""
        self._goal = None  # (x, y, frame_id)
        self._state = "no_goal"
        self._driving = False
        self.ticks = 0
        self.commands = 0

    def on_scan(self, ranges, angle_min, angle_increment, range_min, range_max, t, frame_id="") -> None:
        with self._lock:
            self._scan = (ranges, angle_min, angle_increment, range_min, range_max, frame_id)
            self._scan_t = t

    def on_odom(self, x, y, yaw, t, frame_id="", v=0.0, w=0.0) -> None:
        """Pose (odom frame) and the base's measured (v, w) (the Odometry twist; the guard's braking check)."""
        with self._lock:
            self._pose = (float(x), float(y), float(yaw))
            self._velocity = (float(v), float(w))
            self._odom_t = t
            self._odom_frame = _frame(frame_id)

    def on_goal(self, x, y, t, frame_id="") -> None:
        """A new goal (odom frame): restarts the episode (history, arrived latch)."""
        with self._lock:
            self._goal = (float(x), float(y), _frame(frame_id))
            self._driving = False  # the next driving tick resets the controller

    @property
    def state(self) -> str:
        return self._state

    def goal_in_robot_frame(self) -> tuple[float, float] | None:
        if self._goal is None or self._pose is None:
            return None
        gx, gy, _ = self._goal
        x, y, yaw = self._pose
        dx, dy = gx - x, gy - y
        c, s = math.cos(yaw), math.sin(yaw)
        return c * dx + s * dy, -s * dx + c * dy

    def tick(self, t: float) -> tuple[float, float, str]:
        """The command now: ``(v, w, state)``; (0, 0) unless the state is ``driving``."""
        with self._lock:
            self.ticks += 1
            state = self._check(t)
            v = w = 0.0
            if state == "driving":
                if not self._driving:
                    self.ctl.reset()
                    self._driving = True
                ranges, amin, inc, rmin, rmax, _ = self._scan
                goal = self.goal_in_robot_frame()
                v, w = self.ctl.act(ranges, amin + self.p.lidar_yaw, inc, rmax, goal, range_min=rmin)
                if self.ctl.arrived:
                    state = "arrived"
                    v = w = 0.0
                else:
                    if self.p.max_v is not None:
                        v = min(v, float(self.p.max_v))
                    if self.p.max_w is not None:
                        w = max(-float(self.p.max_w), min(w, float(self.p.max_w)))
                    if self.p.guard:
                        v = guard_command(
                            self.ctl.last_scan,
                            v,
                            w,
                            goal,
                            margin=self.p.guard_margin,
                            horizon=self.p.guard_horizon,
                            **self._braking(),
                        )
                    self.commands += 1
            elif state != "arrived":
                self._driving = False
            self._state = state
            return v, w, state

    def _braking(self) -> dict:
        """The guard's braking check (``~guard_accel``): the base's limits and its measured velocity."""
        if self.p.guard_accel is None:
            return {}
        return {"velocity": self._velocity, "accel": tuple(self.p.guard_accel)}

    def _check(self, t: float) -> str:
        if self._goal is None:
            return "no_goal"
        if self._state == "arrived" and self._driving:
            return "arrived"  # latched until a new goal (on_goal clears _driving)
        if self._scan is None:
            return "no_scan"
        if t - self._scan_t > self.p.scan_timeout:
            return "stale_scan"
        if self._pose is None:
            return "no_odom"
        if t - self._odom_t > self.p.odom_timeout:
            return "stale_odom"
        gframe = self._goal[2]
        if gframe and self._odom_frame and gframe != self._odom_frame:
            return "goal_frame"
        return "driving"


def _flag(value) -> bool:
    """A boolean ROS param: YAML booleans, or the strings true/false/1/0/on/off (any case)."""
    if isinstance(value, bool):
        return value
    text = str(value).strip().lower()
    if text in ("true", "1", "on", "yes"):
        return True
    if text in ("false", "0", "off", "no"):
        return False
    raise DeployError(f"lognav ros-node: ~guard must be true or false, got {value!r}")


def _limits(value) -> list[float]:
    """``~guard_accel``: two positive numbers (m/s^2, rad/s^2), as a list or a string "1.0 3.0"."""
    items = value.replace(",", " ").split() if isinstance(value, str) else list(value)
    try:
        out = [float(x) for x in items]
    except (TypeError, ValueError):
        out = []
    if len(out) != 2 or min(out) <= 0.0:
        raise DeployError(
            f"lognav ros-node: ~guard_accel must be two positive numbers (m/s^2, rad/s^2), got {value!r}"
        )
    return out


def _frame(frame_id: str) -> str:
    return (frame_id or "").lstrip("/")


def resolve_params(rospy, cli: dict) -> NodeParams:
    """Effective parameters: a CLI value that is not None, else the private ROS param, else the default;
    the effective values are written back to the parameter server (``rosparam get`` shows them)."""
    defaults = NodeParams()
    values = {}
    for name in PARAM_NAMES:
        v = cli.get(name)
        if v is None:
            v = rospy.get_param("~" + name, getattr(defaults, name))
        values[name] = v
    p = NodeParams(**values)
    p.policy = str(p.policy)
    p.rate, p.scan_timeout, p.odom_timeout = float(p.rate), float(p.scan_timeout), float(p.odom_timeout)
    p.lidar_yaw, p.threads = float(p.lidar_yaw), int(p.threads)
    p.guard = _flag(p.guard)
    p.guard_margin, p.guard_horizon = float(p.guard_margin), float(p.guard_horizon)
    if p.guard_accel is not None:
        p.guard_accel = _limits(p.guard_accel)
    for name in PARAM_NAMES:
        v = getattr(p, name)
        if v is not None:
            rospy.set_param("~" + name, v)
    return p


def run_node(
    cli: dict | None = None, ros_args: list[str] | None = None, name: str = "lognav_controller"
) -> int:
    """Start the node and spin until ROS shuts it down (Ctrl-C, rosnode kill). ``cli``: NodeParams
    fields given on the command line; ``ros_args``: remappings / ``_param:=value`` / ``__name:=``."""
    from lognav.deploy.rosenv import import_ros, yaw_from_quaternion

    ros = import_ros()
    rospy = ros.rospy
    from std_msgs.msg import String

    rospy.init_node(name, argv=["lognav-ros-node", *(ros_args or [])])
    p = resolve_params(rospy, cli or {})
    if not p.policy:
        raise DeployError(
            "lognav ros-node: no policy: give --policy FILE.onnx (or 'reactive' / 'goal-seek'), "
            "or set the private ROS param ~policy"
        )
    if p.rate <= 0:
        raise DeployError(f"lognav ros-node: ~rate must be positive, got {p.rate}")
    ctl = make_controller(p.policy, goal_tolerance=p.goal_tolerance, threads=p.threads)
    core = NavCore(ctl, p)
    pub = rospy.Publisher("cmd_vel", ros.Twist, queue_size=1)
    state_pub = rospy.Publisher("~state", String, queue_size=1, latch=True)

    def on_scan(msg):
        core.on_scan(
            msg.ranges,
            msg.angle_min,
            msg.angle_increment,
            msg.range_min,
            msg.range_max,
            rospy.get_time(),
            msg.header.frame_id,
        )

    def on_odom(msg):
        q = msg.pose.pose.orientation
        pos = msg.pose.pose.position
        twist = msg.twist.twist
        core.on_odom(
            pos.x,
            pos.y,
            yaw_from_quaternion(q.x, q.y, q.z, q.w),
            rospy.get_time(),
            msg.header.frame_id,
            v=twist.linear.x,
            w=twist.angular.z,
        )

    def on_goal(msg):
        core.on_goal(msg.pose.position.x, msg.pose.position.y, rospy.get_time(), msg.header.frame_id)
        rospy.loginfo(
            "lognav: new goal (%.2f, %.2f) in '%s'",
            msg.pose.position.x,
            msg.pose.position.y,
            msg.header.frame_id,
        )

    rospy.Subscriber("scan", ros.LaserScan, on_scan, queue_size=1, buff_size=2**20)
    rospy.Subscriber("odom", ros.Odometry, on_odom, queue_size=1)
    rospy.Subscriber("move_base_simple/goal", ros.PoseStamped, on_goal, queue_size=1)
    last = {"state": None}

    def tick(_event=None):
        try:
            v, w, state = core.tick(rospy.get_time())
        except Exception as e:  # a malformed scan must not leave the last command running
            v = w = 0.0
            state = "error"
            rospy.logerr_throttle(5.0, f"lognav: {type(e).__name__}: {e}")
        msg = ros.Twist()
        msg.linear.x, msg.angular.z = v, w
        pub.publish(msg)
        if state != last["state"]:
            last["state"] = state
            state_pub.publish(String(data=state))
            rospy.loginfo("lognav: %s", state)

    def stop():
        try:
            pub.publish(ros.Twist())
        except Exception:  # pragma: no cover - the master may already be gone
            pass

    rospy.on_shutdown(stop)
    rospy.loginfo(
        "lognav: controller %s (%s) at %.1f Hz, scan timeout %.2f s, guard %s",
        p.policy,
        getattr(ctl, "method", ctl.name),
        p.rate,
        p.scan_timeout,
        "on" if p.guard else "off",
    )
    rospy.Timer(rospy.Duration(1.0 / p.rate), tick)
    rospy.spin()
    return 0

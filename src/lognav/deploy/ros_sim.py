"""`lognav ros-sim`: a simulated robot behind real ROS topics (sim in the loop).

The bridge runs a `lognav.sim.World` in real time and talks to the controller exactly as a TurtleBot's
drivers would: it publishes each robot's ``scan`` (sensor_msgs/LaserScan) and ``odom``
(nav_msgs/Odometry) and applies the newest ``cmd_vel`` (geometry_msgs/Twist) for one step of ``dt``
(0.1 s) each tick; a command older than ``cmd_timeout`` counts as zero (a robot base's watchdog). With
one robot the topics are at the root (``/scan``, ``/odom``, ``/cmd_vel``); with N robots under
``robot_<i>/``. With ``publish_goal`` (default) it also publishes the robot's goal once, latched, on
``move_base_simple/goal`` in the odom frame.

Frames: the odom frame of a robot is its start pose (as a real base's odometry starts at 0, 0, 0), so
the odometry, the goal and the twist are what the robot's own drivers would report. Lidars:
``policy`` - the simulator's own 180-degree, 960-beam, 6 m fan; ``360`` - a 360-degree, 959-beam
(0.375 degree), 8 m sweep from angle_min ~ -pi, like an RPLidar on a TurtleBot (two 180-degree casts,
every second beam). Misses are published as +inf (REP 117).

The world's clock starts when the first command arrives (the controller's start-up does not eat the
scenario's time limit). The run ends when every robot has arrived, collided or timed out, after
``max_time`` s of simulated time, or when no command came within ``start_timeout`` s; the result
(per robot: arrived, collided, timed out, time, path length, goal distance, commands received and
their v / w ranges) is printed as one JSON line and written to ``result`` when given.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np

from lognav.deploy.lidars import Lidar
from lognav.sim import World


def _finite(x) -> float | None:
    x = float(x)
    return x if math.isfinite(x) else None


def _compose_inverse(origin, pose):
    """``pose`` (world) expressed in the frame whose origin is ``origin`` (world): x, y, yaw."""
    ox, oy, oth = origin
    dx, dy = pose[0] - ox, pose[1] - oy
    c, s = math.cos(oth), math.sin(oth)
    yaw = (pose[2] - oth + math.pi) % (2 * math.pi) - math.pi
    return c * dx + s * dy, -s * dx + c * dy, yaw


def run_sim(
    scenario: str = "real_static",
    seed: int = 0,
    lidar: str = "policy",
    publish_goal: bool = True,
    cmd_timeout: float = 0.5,
    max_time: float | None = None,
    start_timeout: float = 60.0,
    result: str | Path | None = None,
    ros_args: list[str] | None = None,
    name: str = "lognav_sim",
) -> dict:
    """Run the bridge until the episode ends (see the module docstring); returns the result dict."""
    from lognav.deploy.rosenv import import_ros, quaternion_from_yaw

    ros = import_ros()
    rospy = ros.rospy
    world = World.from_scenario(scenario, seed=seed)
    lid = Lidar(lidar)
    rospy.init_node(name, argv=["lognav-ros-sim", *(ros_args or [])], disable_signals=False)
    n = world.n
    prefix = [""] if n == 1 else [f"robot_{i}/" for i in range(n)]
    origins = world.poses.copy()
    scan_pubs = [rospy.Publisher(p + "scan", ros.LaserScan, queue_size=1) for p in prefix]
    odom_pubs = [rospy.Publisher(p + "odom", ros.Odometry, queue_size=1) for p in prefix]
    cmd = np.zeros((n, 2))
    cmd_t = np.full(n, -math.inf)
    stats = {
        "n": np.zeros(n, np.int64),
        "v_min": np.full(n, math.inf),
        "v_max": np.full(n, -math.inf),
        "w_min": np.full(n, math.inf),
        "w_max": np.full(n, -math.inf),
    }

    def on_cmd(msg, i):
        v, w = float(msg.linear.x), float(msg.angular.z)
        cmd[i] = (v, w) if math.isfinite(v) and math.isfinite(w) else (0.0, 0.0)
        cmd_t[i] = time.monotonic()
        stats["n"][i] += 1
        stats["v_min"][i] = min(stats["v_min"][i], v)
        stats["v_max"][i] = max(stats["v_max"][i], v)
        stats["w_min"][i] = min(stats["w_min"][i], w)
        stats["w_max"][i] = max(stats["w_max"][i], w)

    subs = [
        rospy.Subscriber(p + "cmd_vel", ros.Twist, on_cmd, callback_args=i, queue_size=1)
        for i, p in enumerate(prefix)
    ]
    goal_pubs = []
    if publish_goal:
        for i, p in enumerate(prefix):
            gp = rospy.Publisher(p + "move_base_simple/goal", ros.PoseStamped, queue_size=1, latch=True)
            gx, gy, _ = _compose_inverse(origins[i], (world.goals[i, 0], world.goals[i, 1], 0.0))
            msg = ros.PoseStamped()
            msg.header.frame_id = p + "odom"
            msg.header.stamp = rospy.Time.now()
            msg.pose.position.x, msg.pose.position.y = gx, gy
            msg.pose.orientation.w = 1.0
            gp.publish(msg)
            goal_pubs.append(gp)

    def publish_state(applied):
        now = rospy.Time.now()
        ranges = lid.scans(world)
        for i, p in enumerate(prefix):
            s = ros.LaserScan()
            s.header.stamp, s.header.frame_id = now, p + "base_scan"
            s.angle_min, s.angle_max, s.angle_increment = lid.angle_min, lid.angle_max, lid.angle_increment
            s.time_increment, s.scan_time = 0.0, world.dt
            s.range_min, s.range_max = 0.0, lid.range_max
            s.ranges = ranges[i].tolist()
            scan_pubs[i].publish(s)
            o = ros.Odometry()
            o.header.stamp, o.header.frame_id, o.child_frame_id = now, p + "odom", p + "base_footprint"
            x, y, yaw = _compose_inverse(origins[i], world.poses[i])
            o.pose.pose.position.x, o.pose.pose.position.y = x, y
            qx, qy, qz, qw = quaternion_from_yaw(yaw)
            o.pose.pose.orientation.x, o.pose.pose.orientation.y = qx, qy
            o.pose.pose.orientation.z, o.pose.pose.orientation.w = qz, qw
            o.twist.twist.linear.x, o.twist.twist.angular.z = float(applied[i, 0]), float(applied[i, 1])
            odom_pubs[i].publish(o)

    rospy.loginfo("lognav-sim: %s seed %d, %d robot(s), lidar %s", scenario, seed, n, lidar)
    rate = rospy.Rate(1.0 / world.dt)
    started = None
    t_wall0 = time.monotonic()
    applied = np.zeros((n, 2))
    reason = "done"
    while not rospy.is_shutdown():
        publish_state(applied)
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            reason = "shutdown"
            break
        now = time.monotonic()
        if started is None:
            if np.isfinite(cmd_t).any():
                started = now
                rospy.loginfo("lognav-sim: first command received, the clock starts")
            elif now - t_wall0 > start_timeout:
                reason = "no_commands"
                break
            else:
                continue
        fresh = (now - cmd_t) <= cmd_timeout
        applied = np.where(fresh[:, None], cmd, 0.0)
        world.step(applied)
        if world.done:
            break
        if max_time is not None and world.t >= max_time - 1e-9:
            reason = "max_time"
            break
    publish_state(np.zeros((n, 2)))
    out = {
        "scenario": scenario,
        "seed": seed,
        "lidar": lidar,
        "reason": reason,
        "t": round(world.t, 3),
        "wall_s": round(time.monotonic() - (started or t_wall0), 3),
        "robots": [
            {
                "arrived": bool(world.arrived[i]),
                "collided": bool(world.collided[i]),
                "timed_out": bool(world.timed_out[i]),
                "path_length": round(float(world.path_length[i]), 3),
                "goal_distance": round(float(world.goal_distances()[i]), 3),
                "commands": int(stats["n"][i]),
                "v_range": [_finite(stats["v_min"][i]), _finite(stats["v_max"][i])],
                "w_range": [_finite(stats["w_min"][i]), _finite(stats["w_max"][i])],
            }
            for i in range(n)
        ],
    }
    del subs, goal_pubs
    text = json.dumps(out)
    print(text, flush=True)
    if result:
        Path(result).write_text(text + "\n")
    rospy.signal_shutdown("lognav-sim: " + reason)
    return out

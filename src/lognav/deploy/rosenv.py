"""Import ROS 1 (rospy and the message modules) from Debian's packages into the project's Python.

Debian ships ROS 1 Noetic-era packages (``python3-rospy``, ``python3-rosmaster``, ``python3-sensor-msgs``,
``python3-geometry-msgs``, ``python3-nav-msgs``, ``python3-rostopic``; `scripts/install_ros.sh` installs
them) into ``/usr/lib/python3/dist-packages``. That directory is *appended* to ``sys.path`` (never
prepended): the project's own numpy, yaml, ... keep precedence, and only the ROS modules, which the
virtual environment does not have, come from Debian.
"""

from __future__ import annotations

import importlib
import os
import shutil
import sys
from types import SimpleNamespace

from lognav.deploy.errors import RosUnavailableError

DIST_PACKAGES = "/usr/lib/python3/dist-packages"
INSTALL_HINT = (
    "install ROS 1 from Debian's packages: scripts/install_ros.sh (apt-get install -y "
    "--no-install-recommends python3-rospy python3-rosmaster python3-sensor-msgs python3-geometry-msgs "
    "python3-nav-msgs python3-rostopic)"
)


def _add_dist_packages() -> None:
    extra = os.environ.get("LOGNAV_ROS_PYTHONPATH", DIST_PACKAGES)
    for d in extra.split(os.pathsep):
        if d and os.path.isdir(d) and d not in sys.path:
            sys.path.append(d)


def import_ros() -> SimpleNamespace:
    """``ros.rospy``, ``ros.LaserScan``, ``ros.Odometry``, ``ros.PoseStamped``, ``ros.Twist``,
    ``ros.Clock`` (rosgraph_msgs) - or `RosUnavailableError` with the install command."""
    try:
        import rospy  # noqa: F401  (a ROS environment sourced on the robot: use it as it is)
    except ImportError:
        _add_dist_packages()
    try:
        rospy = importlib.import_module("rospy")
        from geometry_msgs.msg import PoseStamped, Twist
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import LaserScan
    except ImportError as e:
        raise RosUnavailableError(f"ROS 1 (rospy) is not importable ({e}); {INSTALL_HINT}") from None
    try:
        from rosgraph_msgs.msg import Clock
    except ImportError:  # pragma: no cover - rosgraph_msgs comes with rospy
        Clock = None
    return SimpleNamespace(
        rospy=rospy, LaserScan=LaserScan, Odometry=Odometry, PoseStamped=PoseStamped, Twist=Twist, Clock=Clock
    )


def ros_available() -> bool:
    """True when rospy and the message modules import (appending Debian's dist-packages if needed)."""
    try:
        import_ros()
    except RosUnavailableError:
        return False
    return True


def rosmaster_command() -> str | None:
    """The ``rosmaster`` executable, or None."""
    return shutil.which("rosmaster")


def yaw_from_quaternion(x: float, y: float, z: float, w: float) -> float:
    """Heading (rad) of a quaternion: rotation about z (the planar robot's yaw)."""
    import math

    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def quaternion_from_yaw(yaw: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation by ``yaw`` about z."""
    import math

    return 0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0)

#!/usr/bin/env bash
# Install ROS 1 (rospy, rosmaster, the message packages, rostopic) from Debian's own packages, only when
# rospy is not importable yet. Idempotent: a second run checks and returns at once.
#
# The check uses the project's Python ($PYTHON, default .venv/bin/python, else python3) with
# /usr/lib/python3/dist-packages appended (not prepended) to sys.path, which is exactly how lognav's ROS
# commands import rospy (lognav.deploy.rosenv). Needs root (or sudo) and network access to the Debian
# mirror when something is missing. Usage: scripts/install_ros.sh   (from anywhere)
set -euo pipefail
cd "$(dirname "$0")/.."

PYTHON="${PYTHON:-}"
if [ -z "$PYTHON" ]; then
    if [ -x .venv/bin/python ]; then PYTHON=.venv/bin/python; else PYTHON=python3; fi
fi
DIST=/usr/lib/python3/dist-packages
PACKAGES="python3-rospy python3-rosmaster python3-sensor-msgs python3-geometry-msgs python3-nav-msgs python3-rostopic"

have_ros() {
    command -v rosmaster >/dev/null 2>&1 || return 1
    "$PYTHON" - "$DIST" <<'PY' >/dev/null 2>&1
import sys
sys.path.append(sys.argv[1])
import rospy, rosgraph, sensor_msgs.msg, geometry_msgs.msg, nav_msgs.msg  # noqa: F401
PY
}

packages_installed() {
    command -v dpkg-query >/dev/null 2>&1 || return 1
    local p
    for p in $PACKAGES; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || return 1
    done
}

if have_ros; then
    echo "install_ros.sh: ROS 1 already present (rospy importable from $PYTHON, rosmaster on PATH)"
    exit 0
fi
if packages_installed; then
    # e.g. the project's virtual environment does not exist yet, or another Python is first on PATH
    echo "install_ros.sh: the ROS packages are installed, but rospy does not import from $PYTHON" >&2
    exit 0
fi

if ! command -v apt-get >/dev/null 2>&1; then
    echo "install_ros.sh: no apt-get here; install $PACKAGES by hand (Debian/Ubuntu packages)" >&2
    exit 1
fi
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
        echo "install_ros.sh: need root (or sudo) to apt-get install $PACKAGES" >&2
        exit 1
    fi
fi
echo "install_ros.sh: installing $PACKAGES"
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
# shellcheck disable=SC2086
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $PACKAGES

if have_ros; then
    echo "install_ros.sh: ROS 1 installed (rospy importable from $PYTHON with $DIST appended)"
else
    echo "install_ros.sh: installed the packages, but rospy does not import from $PYTHON (another Python?)" >&2
fi

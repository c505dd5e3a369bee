"""Physical and sensor constants of the lognav world (DESIGN section 3; paper Table I and section III).

Frames: world frame x right, y up; a pose is (x, y, theta) with theta the heading in radians,
counter-clockwise from +x. The robot frame has x forward and y to the left.
"""

import numpy as np

DT = 0.1
"""Simulation time step (s)."""

ROBOT_RADIUS = 0.17
"""Robot disc radius (m), paper Table I."""

V_MAX = 0.6
"""Linear velocity limit (m/s); v is clipped to [0, V_MAX]."""

W_MAX = 0.9
"""Angular velocity limit (rad/s); w is clipped to [-W_MAX, W_MAX]."""

GOAL_TOLERANCE = 0.3
"""A robot arrives when its centre is within this distance of its goal (m)."""

N_BEAMS = 960
"""Lidar beams per scan."""

MAX_RANGE = 6.0
"""Lidar maximum range (m); a beam that hits nothing reads exactly this value."""

FOV = np.pi
"""Lidar field of view (rad), centred on the heading."""

BEAM_ANGLES = np.linspace(-np.pi / 2, np.pi / 2, N_BEAMS)
"""`(960,)` float64 beam bearings in the robot frame (rad): beam 0 points right, beam 959 left."""

# Collision kinds recorded per robot (`World.collision_kind`).
NO_COLLISION = 0
HIT_STATIC = 1
HIT_ROBOT = 2
HIT_PEDESTRIAN = 3
COLLISION_KIND_NAMES = {
    NO_COLLISION: "none",
    HIT_STATIC: "static",
    HIT_ROBOT: "robot",
    HIT_PEDESTRIAN: "pedestrian",
}

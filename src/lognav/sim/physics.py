"""Unicycle kinematics, collision and arrival checks, compiled with Numba.

One call of `advance` moves every active robot through one time step in `n_sub` equal sub-steps of the
exact arc, and after each sub-step checks every moved robot against static geometry, the other robots
and the pedestrians. A robot that collides or arrives stops where it is (at that sub-step) and is no
longer active; it stays in the world as an obstacle for the others.
"""

import math

import numpy as np
from numba import njit

from lognav.sim.constants import HIT_PEDESTRIAN, HIT_ROBOT, HIT_STATIC


@njit(cache=True)
def arc_step(x, y, th, v, w, dt):
    """Exact unicycle motion over `dt` seconds at constant (v m/s, w rad/s); straight when w == 0."""
    if abs(w) < 1e-9:
        return x + v * dt * math.cos(th), y + v * dt * math.sin(th), th
    th2 = th + w * dt
    r = v / w
    return x + r * (math.sin(th2) - math.sin(th)), y - r * (math.cos(th2) - math.cos(th)), th2


@njit(cache=True)
def point_segment_distance(px, py, x1, y1, x2, y2):
    """Distance (m) from point (px, py) to segment (x1, y1)-(x2, y2)."""
    ex = x2 - x1
    ey = y2 - y1
    ee = ex * ex + ey * ey
    u = 0.0
    if ee > 0.0:
        u = ((px - x1) * ex + (py - y1) * ey) / ee
        if u < 0.0:
            u = 0.0
        elif u > 1.0:
            u = 1.0
    dx = px - (x1 + u * ex)
    dy = py - (y1 + u * ey)
    return math.sqrt(dx * dx + dy * dy)


@njit(cache=True)
def disc_hits_static(x, y, r, circles, segments):
    """True when the disc (x, y, r) overlaps a static circle or touches a segment (polygon edge, wall).

    A disc inside a convex polygon without touching its edges is impossible to reach by continuous motion
    from outside, and start positions are checked against polygon interiors when they are sampled.
    """
    for k in range(circles.shape[0]):
        dx = x - circles[k, 0]
        dy = y - circles[k, 1]
        rr = r + circles[k, 2]
        if dx * dx + dy * dy < rr * rr:
            return True
    for k in range(segments.shape[0]):
        if point_segment_distance(x, y, segments[k, 0], segments[k, 1], segments[k, 2], segments[k, 3]) < r:
            return True
    return False


@njit(cache=True)
def advance(
    poses,
    actions,
    active,
    goals,
    radius,
    goal_tol,
    dt,
    n_sub,
    robot_contact,
    circles,
    segments,
    peds_from,
    peds_to,
    peds_visible,
    arrived,
    collided,
    kind,
    path_length,
):
    """Move active robots one step; update flags in place. Returns the number of robots that finished.

    poses `(N, 3)` float64 (modified), actions `(N, 2)` float64 (v, w) already clipped,
    active `(N,)` bool (modified), goals `(N, 2)`, radius scalar (m), goal_tol (m), dt (s), n_sub >= 1,
    robot_contact (m): two robots collide when their centres are closer than this (2 * radius in the
    simulator's semantics; more with a training margin, `World(robot_margin=...)`),
    circles `(C, 3)`, segments `(S, 4)`, peds_from / peds_to `(P, 3)` pedestrian discs at the start and the
    end of the step (linearly interpolated over sub-steps), peds_visible `(P,)` bool,
    arrived / collided `(N,)` bool, kind `(N,)` int8, path_length `(N,)` float64 (all modified).
    """
    n = poses.shape[0]
    h = dt / n_sub
    finished = 0
    moving = np.zeros(n, dtype=np.bool_)
    for i in range(n):
        moving[i] = active[i]
    contact_sq = robot_contact * robot_contact
    for sub in range(n_sub):
        frac = (sub + 1.0) / n_sub
        for i in range(n):
            if moving[i]:
                x, y, th = arc_step(poses[i, 0], poses[i, 1], poses[i, 2], actions[i, 0], actions[i, 1], h)
                poses[i, 0] = x
                poses[i, 1] = y
                poses[i, 2] = th
                path_length[i] += actions[i, 0] * h
        hit = np.zeros(n, dtype=np.int8)
        for i in range(n):
            if not moving[i]:
                continue
            x = poses[i, 0]
            y = poses[i, 1]
            if disc_hits_static(x, y, radius, circles, segments):
                hit[i] = HIT_STATIC
                continue
            for j in range(n):
                if j == i:
                    continue
                dx = x - poses[j, 0]
                dy = y - poses[j, 1]
                if dx * dx + dy * dy < contact_sq:
                    hit[i] = HIT_ROBOT
                    break
            if hit[i] != 0:
                continue
            for p in range(peds_from.shape[0]):
                if not peds_visible[p]:
                    continue
                qx = peds_from[p, 0] + frac * (peds_to[p, 0] - peds_from[p, 0])
                qy = peds_from[p, 1] + frac * (peds_to[p, 1] - peds_from[p, 1])
                rr = radius + peds_to[p, 2]
                dx = x - qx
                dy = y - qy
                if dx * dx + dy * dy < rr * rr:
                    hit[i] = HIT_PEDESTRIAN
                    break
        for i in range(n):
            if not moving[i]:
                continue
            if hit[i] != 0:
                collided[i] = True
                kind[i] = hit[i]
                moving[i] = False
                active[i] = False
                finished += 1
                continue
            dx = poses[i, 0] - goals[i, 0]
            dy = poses[i, 1] - goals[i, 1]
            if dx * dx + dy * dy <= goal_tol * goal_tol:
                arrived[i] = True
                moving[i] = False
                active[i] = False
                finished += 1
    for i in range(n):
        th = poses[i, 2]
        poses[i, 2] = math.atan2(math.sin(th), math.cos(th))
    return finished

"""Exact analytic 2D lidar: ray vs circle and ray vs segment, compiled with Numba.

Each robot casts `N_BEAMS` rays from its centre at bearings `BEAM_ANGLES` (robot frame). A ray returns
the distance to the first primitive it meets, or `max_range` when it meets none within range.

Culling keeps the cost proportional to what a robot actually sees: every primitive is moved into the
robot frame once (no trigonometry per beam; beam directions are a fixed table), discarded when it is
out of range or wholly behind the robot (x < 0, where no beam of the 180-degree fan points), and
otherwise intersected only with the beams inside the angular interval it subtends.
"""

import math

import numpy as np
from numba import njit

from lognav.sim.constants import BEAM_ANGLES, MAX_RANGE

BEAM_COS = np.cos(BEAM_ANGLES)
BEAM_SIN = np.sin(BEAM_ANGLES)
_ANGLE_STEP = float(BEAM_ANGLES[1] - BEAM_ANGLES[0])
_ANGLE_FIRST = float(BEAM_ANGLES[0])


@njit(cache=True, inline="always")
def _beam_range(lo_angle, hi_angle, first, step, n):
    """Indices [i0, i1] of beams with bearing in [lo_angle, hi_angle] (one beam of margin each side)."""
    i0 = int(math.floor((lo_angle - first) / step)) - 1
    i1 = int(math.ceil((hi_angle - first) / step)) + 1
    if i0 < 0:
        i0 = 0
    if i1 > n - 1:
        i1 = n - 1
    return i0, i1


@njit(cache=True)
def _cast_one(
    px,
    py,
    th,
    circles,
    segments,
    n_two_sided,
    discs,
    skip_disc,
    beam_cos,
    beam_sin,
    first,
    step,
    max_range,
    out,
):
    """Fill `out` `(n_beams,)` with the ranges seen from pose (px, py, th).

    segments[n_two_sided:] are edges of convex polygons wound counter-clockwise: a ray from outside meets a
    polygon's front-facing edge first, so edges facing away from the origin are skipped (back-face culling).
    """
    n = out.shape[0]
    for b in range(n):
        out[b] = max_range
    c = math.cos(th)
    s = math.sin(th)
    two_pi = 2.0 * math.pi
    # Circles: static circles then dynamic discs (robots, pedestrians), same treatment.
    n_static = circles.shape[0]
    for k in range(n_static + discs.shape[0]):
        if k < n_static:
            gx = circles[k, 0]
            gy = circles[k, 1]
            r = circles[k, 2]
        else:
            if k - n_static == skip_disc:
                continue
            gx = discs[k - n_static, 0]
            gy = discs[k - n_static, 1]
            r = discs[k - n_static, 2]
        dx = gx - px
        dy = gy - py
        # centre in the robot frame
        cx = c * dx + s * dy
        cy = -s * dx + c * dy
        if cx < -r:
            continue
        d2 = cx * cx + cy * cy
        d = math.sqrt(d2)
        if d - r >= max_range:
            continue
        if d <= r:  # origin inside the disc: every beam reads 0
            for b in range(n):
                out[b] = 0.0
            continue
        half = math.asin(r / d)
        centre = math.atan2(cy, cx)
        i0, i1 = _beam_range(centre - half, centre + half, first, step, n)
        r2 = r * r
        for b in range(i0, i1 + 1):
            proj = cx * beam_cos[b] + cy * beam_sin[b]
            if proj <= 0.0:
                continue
            disc = proj * proj - (d2 - r2)
            if disc < 0.0:
                continue
            t = proj - math.sqrt(disc)
            if t < out[b]:
                out[b] = t
    # Segments
    for k in range(segments.shape[0]):
        dx1 = segments[k, 0] - px
        dy1 = segments[k, 1] - py
        dx2 = segments[k, 2] - px
        dy2 = segments[k, 3] - py
        ax = c * dx1 + s * dy1
        ay = -s * dx1 + c * dy1
        bx = c * dx2 + s * dy2
        by = -s * dx2 + c * dy2
        if ax < 0.0 and bx < 0.0:
            continue
        ex = bx - ax
        ey = by - ay
        if k >= n_two_sided and ax * ey - ay * ex >= 0.0:
            continue  # back face of a counter-clockwise polygon edge
        # distance from the origin to the segment (range cull)
        ee = ex * ex + ey * ey
        u = 0.0
        if ee > 0.0:
            u = -(ax * ex + ay * ey) / ee
            if u < 0.0:
                u = 0.0
            elif u > 1.0:
                u = 1.0
        qx = ax + u * ex
        qy = ay + u * ey
        if qx * qx + qy * qy >= max_range * max_range:
            continue
        a1 = math.atan2(ay, ax)
        a2 = math.atan2(by, bx)
        delta = a2 - a1
        if delta > math.pi:
            delta -= two_pi
        elif delta < -math.pi:
            delta += two_pi
        lo = a1 if delta >= 0.0 else a2
        hi = lo + abs(delta)
        # The arc [lo, hi] may pass +pi; its part beyond 3*pi/2 maps back to the front fan.
        for shift in range(2):
            lo_s = lo - shift * two_pi
            hi_s = hi - shift * two_pi
            if hi_s < first - step or lo_s > -first + step:
                continue
            i0, i1 = _beam_range(lo_s, hi_s, first, step, n)
            for b in range(i0, i1 + 1):
                dcx = beam_cos[b]
                dcy = beam_sin[b]
                den = dcx * ey - dcy * ex
                if den == 0.0:
                    continue
                t = (ax * ey - ay * ex) / den
                if t < 0.0 or t >= out[b]:
                    continue
                v = (ax * dcy - ay * dcx) / den
                if v < 0.0 or v > 1.0:
                    continue
                out[b] = t


@njit(cache=True)
def _cast_all(
    poses, circles, segments, n_two_sided, discs, skip_disc, beam_cos, beam_sin, first, step, max_range, out
):
    for i in range(poses.shape[0]):
        _cast_one(
            poses[i, 0],
            poses[i, 1],
            poses[i, 2],
            circles,
            segments,
            n_two_sided,
            discs,
            skip_disc[i],
            beam_cos,
            beam_sin,
            first,
            step,
            max_range,
            out[i],
        )


def cast_scans(
    poses, circles, segments, discs, skip_disc=None, max_range=MAX_RANGE, out=None, n_two_sided=None
):
    """Cast the 180-degree fan of every pose.

    poses: `(N, 3)` float64 (x, y, theta) world frame, lidar at the centre.
    circles: `(C, 3)` float64 static circles (x, y, r) metres.
    segments: `(S, 4)` float64 segments (x1, y1, x2, y2) metres (polygon edges, walls).
    discs: `(M, 3)` float64 dynamic discs (robots, pedestrians) (x, y, r).
    skip_disc: `(N,)` int64, row of `discs` that is pose i's own body (-1 for none). Default: i.
    n_two_sided: segments[:n_two_sided] are seen from both sides (walls); the rest are counter-clockwise
      convex-polygon edges, seen only from outside. Default: all two-sided.
    Returns `(N, N_BEAMS)` float32 ranges in metres, `max_range` where nothing is hit.
    """
    poses = np.ascontiguousarray(poses, dtype=np.float64)
    n = poses.shape[0]
    if skip_disc is None:
        skip_disc = np.arange(n, dtype=np.int64)
    if out is None:
        out = np.empty((n, BEAM_COS.shape[0]), dtype=np.float32)
    segments = _as2d(segments, 4)
    n2 = segments.shape[0] if n_two_sided is None else int(n_two_sided)
    _cast_all(
        poses,
        _as2d(circles, 3),
        segments,
        n2,
        _as2d(discs, 3),
        skip_disc,
        BEAM_COS,
        BEAM_SIN,
        _ANGLE_FIRST,
        _ANGLE_STEP,
        float(max_range),
        out,
    )
    return out


def _as2d(a, cols):
    a = np.asarray(a, dtype=np.float64)
    if a.size == 0:
        return np.zeros((0, cols))
    return np.ascontiguousarray(a.reshape(-1, cols))

"""Geometry primitives for building worlds (NumPy; not on the per-step hot path).

Static geometry is kept in the two forms the lidar and collision kernels use: circles `(C, 3)`
(x, y, r) and segments `(S, 4)` (x1, y1, x2, y2). Rectangles and convex polygons become their edges;
their vertex arrays are kept too, to test whether a sampled start lies inside one.
"""

from __future__ import annotations

import numpy as np


def is_convex(vertices) -> bool:
    """True when the vertices `(K, 2)` (K >= 3, either winding) form a strictly convex simple polygon."""
    v = np.asarray(vertices, dtype=np.float64)
    if v.ndim != 2 or v.shape[0] < 3 or v.shape[1] != 2:
        return False
    e = np.roll(v, -1, axis=0) - v
    cross = e[:, 0] * np.roll(e[:, 1], -1) - e[:, 1] * np.roll(e[:, 0], -1)
    if np.any(np.abs(cross) < 1e-12):
        return False
    if not (np.all(cross > 0) or np.all(cross < 0)):
        return False
    # convex and simple: the edge directions turn by exactly 2*pi in total
    ang = np.arctan2(e[:, 1], e[:, 0])
    turn = np.diff(np.concatenate([ang, ang[:1]]))
    turn = (turn + np.pi) % (2 * np.pi) - np.pi
    return bool(abs(abs(turn.sum()) - 2 * np.pi) < 1e-6)


def rectangle_vertices(center, size, angle) -> np.ndarray:
    """`(4, 2)` counter-clockwise corners of a `size` = (width, height) rectangle rotated by `angle`."""
    w, h = size[0] / 2.0, size[1] / 2.0
    local = np.array([[-w, -h], [w, -h], [w, h], [-w, h]])
    c, s = np.cos(angle), np.sin(angle)
    rot = np.array([[c, -s], [s, c]])
    return local @ rot.T + np.asarray(center, dtype=np.float64)


def ccw(vertices) -> np.ndarray:
    """`(K, 2)` float64 vertices in counter-clockwise order (reversed when given clockwise)."""
    v = np.asarray(vertices, dtype=np.float64)
    area2 = np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1])
    return v[::-1].copy() if area2 < 0 else v


def polygon_edges(vertices) -> np.ndarray:
    """`(K, 4)` closed-polygon edges (x1, y1, x2, y2) of `(K, 2)` vertices."""
    v = np.asarray(vertices, dtype=np.float64)
    return np.concatenate([v, np.roll(v, -1, axis=0)], axis=1)


def random_convex_polygon(rng: np.random.Generator, center, circumradius: float) -> np.ndarray:
    """A random convex polygon `(K, 2)`, 3 <= K <= 6, counter-clockwise, inside the circumscribed circle.

    Vertices at sorted random angles on a circle are convex; a random squash (<= 0.6) and rotation keep it
    convex (affine maps preserve convexity). Angles are redrawn until no gap exceeds 2*pi/3, so the shape
    is not a sliver.
    """
    k = int(rng.integers(3, 7))
    while True:
        ang = np.sort(rng.uniform(0, 2 * np.pi, size=k))
        gaps = np.diff(np.concatenate([ang, ang[:1] + 2 * np.pi]))
        if gaps.max() <= 0.8 * np.pi:
            break
    pts = np.stack([np.cos(ang), np.sin(ang)], axis=1) * circumradius
    pts[:, 1] *= rng.uniform(0.6, 1.0)
    rot = rng.uniform(0, 2 * np.pi)
    c, s = np.cos(rot), np.sin(rot)
    return pts @ np.array([[c, -s], [s, c]]).T + np.asarray(center, dtype=np.float64)


def points_in_convex_polygon(points, vertices) -> np.ndarray:
    """`(P,)` bool: which of `points` `(P, 2)` lie inside the convex polygon `vertices` `(K, 2)`."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    v = np.asarray(vertices, dtype=np.float64)
    e = np.roll(v, -1, axis=0) - v  # (K, 2)
    rel = p[:, None, :] - v[None, :, :]  # (P, K, 2)
    cross = e[None, :, 0] * rel[:, :, 1] - e[None, :, 1] * rel[:, :, 0]
    return np.all(cross > 0, axis=1) | np.all(cross < 0, axis=1)


def points_to_segments_distance(points, segments) -> np.ndarray:
    """`(P,)` distance (m) from each point `(P, 2)` to the nearest segment of `(S, 4)`; inf when S == 0."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    s = np.asarray(segments, dtype=np.float64).reshape(-1, 4)
    if s.shape[0] == 0:
        return np.full(p.shape[0], np.inf)
    a = s[None, :, :2]
    e = s[None, :, 2:] - s[None, :, :2]
    ee = np.maximum((e * e).sum(-1), 1e-300)
    u = np.clip(((p[:, None, :] - a) * e).sum(-1) / ee, 0.0, 1.0)
    q = a + u[..., None] * e
    return np.sqrt(((p[:, None, :] - q) ** 2).sum(-1)).min(axis=1)


def points_to_circles_gap(points, circles) -> np.ndarray:
    """`(P,)` distance from each point to the nearest circle's boundary (negative inside); inf when none."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    c = np.asarray(circles, dtype=np.float64).reshape(-1, 3)
    if c.shape[0] == 0:
        return np.full(p.shape[0], np.inf)
    d = np.sqrt(((p[:, None, :] - c[None, :, :2]) ** 2).sum(-1)) - c[None, :, 2]
    return d.min(axis=1)

"""Shortest paths among wall segments: a visibility graph round the wall ends (pure geometry, no robots).

`Geodesic(walls, radius)` answers "how long is the shortest path of a disc of `radius` m from p to g that
keeps clear of every wall" for many (p, g) pairs. Nodes are a regular 16-gon round every wall end that
circumscribes the disc (so the disc fits along each side; going round the 16-gon instead of the circle adds
under 1 cm per corner); an edge p-q exists when the segment stays more than `radius` from every wall
(exactly, by segment-to-segment distance, compiled with Numba; with `radius = 0` it must not touch a wall,
and the 16-gon has a 1 cm radius). Random obstacles are not walls and are ignored. Units: metres.

Used by the trainer's optional geodesic progress reward (config `progress_distance: geodesic`) and by
`benchmarks/path_lengths.py` (the shortest path each test scenario allows).
"""

from __future__ import annotations

import heapq

import numpy as np
from numba import njit

from lognav.sim.physics import point_segment_distance

CORNER_SIDES = 16
POINT_CORNER_M = 0.01  # the 16-gon's inner radius round a wall end when radius = 0


def segments_distance(a, b, walls) -> np.ndarray:
    """`(P, W)` distance (m) between each segment a[i]-b[i] (`(P, 2)` each) and each wall `(W, 4)`; 0 if they cross."""
    a = np.asarray(a, dtype=np.float64).reshape(-1, 1, 2)
    b = np.asarray(b, dtype=np.float64).reshape(-1, 1, 2)
    w = np.asarray(walls, dtype=np.float64).reshape(1, -1, 4)
    c, d = w[..., :2], w[..., 2:]

    def point_seg(p, s0, s1):
        e = s1 - s0
        u = np.clip(((p - s0) * e).sum(-1) / np.maximum((e * e).sum(-1), 1e-300), 0.0, 1.0)
        return np.hypot(*np.moveaxis(p - (s0 + u[..., None] * e), -1, 0))

    def cross(o, p, q):
        return (p[..., 0] - o[..., 0]) * (q[..., 1] - o[..., 1]) - (p[..., 1] - o[..., 1]) * (
            q[..., 0] - o[..., 0]
        )

    d1, d2 = cross(c, d, a), cross(c, d, b)
    d3, d4 = cross(a, b, c), cross(a, b, d)
    crossing = (d1 * d2 < 0) & (d3 * d4 < 0)
    dist = np.minimum(
        np.minimum(point_seg(a, c, d), point_seg(b, c, d)),
        np.minimum(point_seg(c, a, b), point_seg(d, a, b)),
    )
    return np.where(crossing, 0.0, dist)


@njit(cache=True)
def min_wall_distance(a, b, walls):
    """`(P,)` m: the smallest `segments_distance` of each segment a[i]-b[i] to any wall (compiled)."""
    out = np.empty(a.shape[0])
    for i in range(a.shape[0]):
        ax, ay, bx, by = a[i, 0], a[i, 1], b[i, 0], b[i, 1]
        best = np.inf
        for j in range(walls.shape[0]):
            cx, cy, dx, dy = walls[j, 0], walls[j, 1], walls[j, 2], walls[j, 3]
            d1 = (dx - cx) * (ay - cy) - (dy - cy) * (ax - cx)
            d2 = (dx - cx) * (by - cy) - (dy - cy) * (bx - cx)
            d3 = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
            d4 = (bx - ax) * (dy - ay) - (by - ay) * (dx - ax)
            if d1 * d2 < 0 and d3 * d4 < 0:
                best = 0.0
                break
            d = min(
                min(
                    point_segment_distance(ax, ay, cx, cy, dx, dy),
                    point_segment_distance(bx, by, cx, cy, dx, dy),
                ),
                min(
                    point_segment_distance(cx, cy, ax, ay, bx, by),
                    point_segment_distance(dx, dy, ax, ay, bx, by),
                ),
            )
            best = min(best, d)
        out[i] = best
    return out


class Geodesic:
    """Shortest disc paths among `walls` `(W, 4)` m for a disc of `radius` m; the node graph is built once."""

    def __init__(self, walls, radius: float = 0.0, bounds=None):
        self.walls = np.asarray(walls, dtype=np.float64).reshape(-1, 4)
        self.radius = float(radius)
        self.nodes = self._corner_nodes(bounds)
        k = len(self.nodes)
        self.graph = np.full((k, k), np.inf)
        if k:
            i, j = np.triu_indices(k, 1)
            ok = self.visible(self.nodes[i], self.nodes[j])
            length = np.hypot(*(self.nodes[i] - self.nodes[j]).T)
            self.graph[i[ok], j[ok]] = self.graph[j[ok], i[ok]] = length[ok]

    def _corner_nodes(self, bounds) -> np.ndarray:
        if self.walls.shape[0] == 0:
            return np.zeros((0, 2))
        ends = np.unique(np.round(self.walls.reshape(-1, 2), 9), axis=0)
        ang = np.arange(CORNER_SIDES) * 2 * np.pi / CORNER_SIDES
        inner = max(self.radius, POINT_CORNER_M)
        ring = inner / np.cos(np.pi / CORNER_SIDES) * (1 + 1e-6) * np.stack([np.cos(ang), np.sin(ang)], 1)
        cand = (ends[:, None, :] + ring[None]).reshape(-1, 2)
        if bounds is not None:
            x0, y0, x1, y1 = bounds
            inside = (cand[:, 0] >= x0) & (cand[:, 0] <= x1) & (cand[:, 1] >= y0) & (cand[:, 1] <= y1)
            cand = cand[inside]
        clear = min_wall_distance(cand, cand, self.walls)
        return cand[clear > self._min_gap()]

    def _min_gap(self) -> float:
        return max(self.radius - 1e-9, 0.0)

    def visible(self, a, b) -> np.ndarray:
        """`(P,)` bool: whether the disc can move straight from a[i] to b[i] (`(P, 2)` m each)."""
        a = np.asarray(a, dtype=np.float64).reshape(-1, 2)
        if self.walls.shape[0] == 0:
            return np.ones(a.shape[0], dtype=bool)
        b = np.ascontiguousarray(np.broadcast_to(np.asarray(b, dtype=np.float64), a.shape))
        return min_wall_distance(np.ascontiguousarray(a), b, self.walls) > self._min_gap()

    def to_goal(self, goal) -> np.ndarray:
        """`(K,)` m: the shortest path from every node to `goal` `(2,)` (inf where none): one Dijkstra."""
        goal = np.asarray(goal, dtype=np.float64).reshape(2)
        k = len(self.nodes)
        if k == 0:
            return np.zeros(0)
        last = np.where(
            self.visible(self.nodes, np.broadcast_to(goal, (k, 2))),
            np.hypot(*(self.nodes - goal).T),
            np.inf,
        )
        best = np.full(k, np.inf)
        heap = [(d, i) for i, d in enumerate(last) if np.isfinite(d)]
        heapq.heapify(heap)
        while heap:
            d, i = heapq.heappop(heap)
            if d >= best[i]:
                continue
            best[i] = d
            nxt = d + self.graph[i]
            for j in np.flatnonzero(nxt < best):
                heapq.heappush(heap, (float(nxt[j]), int(j)))
        return best

    def distance(self, points, goals, tables=None) -> np.ndarray:
        """`(N,)` m: the shortest path from points[i] to goals[i] (`(N, 2)` m each); inf where none.

        `tables`: `(N, K)` `to_goal(goals[i])` rows, when the caller keeps them across calls.
        """
        p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        g = np.asarray(goals, dtype=np.float64).reshape(-1, 2)
        out = np.hypot(*(g - p).T)
        blocked = ~self.visible(p, g)
        k = len(self.nodes)
        if not blocked.any():
            return out
        if k == 0:
            out[blocked] = np.inf
            return out
        if tables is None:
            tables = np.stack([self.to_goal(gi) for gi in g])
        bi = np.flatnonzero(blocked)
        starts = np.repeat(p[bi], k, axis=0)  # (B * K, 2): every blocked point against every node
        seen = self.visible(starts, np.tile(self.nodes, (bi.size, 1))).reshape(bi.size, k)
        legs = np.hypot(*(starts - np.tile(self.nodes, (bi.size, 1))).T).reshape(bi.size, k) + tables[bi]
        out[bi] = np.where(seen, legs, np.inf).min(axis=1)
        return out

"""The paper's reward (section III-B, DESIGN section 6), one function shared by the env and the trainer."""

from __future__ import annotations

import numpy as np

R_ARRIVE = 500.0
R_COLLISION = -500.0
R_STEP = -5.0
PROGRESS_GAIN = 200.0


def paper_reward(prev_goal_dist, goal_dist, arrived, collided) -> np.ndarray:
    """`(N,)` float32: +500 on arrival, -500 on collision, else 200 * (d_prev - d) - 5 (distances in m)."""
    progress = PROGRESS_GAIN * (np.asarray(prev_goal_dist) - np.asarray(goal_dist)) + R_STEP
    r = np.where(collided, R_COLLISION, np.where(arrived, R_ARRIVE, progress))
    return r.astype(np.float32)


class GoalDistance:
    """The distance to the goal that the progress term `200 * (d_prev - d)` uses, for one world.

    `kind = "euclidean"`: the straight line (the paper's `||p - p_g||`). `kind = "geodesic"` (ours, an
    option off by default): the shortest path of a point round the world's walls (`lognav.sim.geodesic`;
    random obstacles are not walls), so that a robot walking along a wall to the opening that leads to its
    goal is paid for progress instead of being charged for it. In a world whose walls do not block the
    straight line (a convex room, no walls) both kinds agree. Only walls are used: the policy still sees
    only its lidar; this changes what it is rewarded for during training.
    """

    def __init__(self, kind: str = "euclidean"):
        if kind not in ("euclidean", "geodesic"):
            raise ValueError(f"GoalDistance kind must be 'euclidean' or 'geodesic', got {kind!r}")
        self.kind = kind
        self._walls = None
        self._geo = None
        self._tables: dict[tuple[float, float], np.ndarray] = {}

    def __call__(self, world) -> np.ndarray:
        """`(N,)` m from each robot's centre to its goal."""
        straight = world.goal_distances()
        if self.kind == "euclidean" or world.walls.shape[0] == 0:
            return straight
        if self._walls is None or not np.array_equal(self._walls, world.walls):
            from lognav.sim.geodesic import Geodesic

            self._walls = world.walls.copy()
            self._geo = Geodesic(self._walls, 0.0, bounds=world.scenario.bounds)
            self._tables = {}
        if len(self._tables) > 1024:
            self._tables = {}
        tables = np.stack([self._table(g) for g in world.goals])
        d = self._geo.distance(world.poses[:, :2], world.goals, tables)
        return np.where(np.isfinite(d), d, straight)  # no path (a robot off the graph): the straight line

    def _table(self, goal) -> np.ndarray:
        key = (float(goal[0]), float(goal[1]))
        if key not in self._tables:
            self._tables[key] = self._geo.to_goal(goal)
        return self._tables[key]

"""Episode generation from a validated `Scenario`: static layout, robot starts and goals.

Everything random is drawn from the `numpy.random.Generator` passed in, in a fixed order, so a seed
fixes the episode bit for bit. Obstacles are placed first (rejection sampling with clearances), then
the robots (starts and goals clear of obstacles and of each other). When the robots cannot be placed
the whole layout is redrawn; when even that fails repeatedly the scenario is over-constrained and a
`ScenarioError` says which part could not be placed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lognav.scenarios.schema import (
    CircleObstacle,
    PolygonObstacle,
    RandomObstacles,
    RectangleObstacle,
    Scenario,
    ScenarioError,
)
from lognav.sim.constants import ROBOT_RADIUS
from lognav.sim.geometry import (
    ccw,
    points_in_convex_polygon,
    points_to_circles_gap,
    points_to_segments_distance,
    polygon_edges,
    random_convex_polygon,
    rectangle_vertices,
)

_OBSTACLE_TRIES = 200
_ROBOT_TRIES = 300
_LAYOUT_TRIES = 40


@dataclass
class StaticLayout:
    """Static geometry of one episode.

    circles `(C, 3)` (x, y, r); polygons: list of `(K, 2)` convex vertex arrays (rectangles included);
    walls `(W, 4)` free segments; segments `(S, 4)` = walls followed by every polygon edge, counter-clockwise
    (what the lidar and the collision check use).
    """

    circles: np.ndarray
    polygons: list[np.ndarray]
    walls: np.ndarray
    segments: np.ndarray = field(init=False)

    def __post_init__(self):
        self.polygons = [ccw(p) for p in self.polygons]
        parts = [self.walls.reshape(-1, 4)] + [polygon_edges(p) for p in self.polygons]
        self.segments = np.ascontiguousarray(np.concatenate(parts, axis=0), dtype=np.float64)

    def clearance(self, points) -> np.ndarray:
        """`(P,)` free distance (m) from each point `(P, 2)` to the static geometry; 0 inside a polygon."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        gap = np.minimum(
            points_to_circles_gap(pts, self.circles), points_to_segments_distance(pts, self.segments)
        )
        for poly in self.polygons:
            gap[points_in_convex_polygon(pts, poly)] = 0.0
        return gap


@dataclass
class Episode:
    layout: StaticLayout
    starts: np.ndarray  # (N, 3) x, y, theta
    goals: np.ndarray  # (N, 2)


def _wall_segments(sc: Scenario) -> np.ndarray:
    walls = [list(w) for w in sc.walls]
    if sc.boundary_walls:
        x0, y0, x1, y1 = sc.bounds
        walls += [[x0, y0, x1, y0], [x1, y0, x1, y1], [x1, y1, x0, y1], [x0, y1, x0, y0]]
    return np.asarray(walls, dtype=np.float64).reshape(-1, 4)


def _fixed_obstacles(sc: Scenario):
    circles, polys = [], []
    for ob in sc.obstacles:
        if isinstance(ob, CircleObstacle):
            circles.append([*ob.center, ob.radius])
        elif isinstance(ob, RectangleObstacle):
            polys.append(rectangle_vertices(ob.center, ob.size, ob.angle))
        elif isinstance(ob, PolygonObstacle):
            polys.append(np.asarray(ob.vertices, dtype=np.float64))
    return circles, polys


def _sample_obstacles(gen: RandomObstacles, rng, circles, polys, bounding, walls) -> int:
    """Append `gen.count` random obstacles to circles / polys (their discs to bounding), in place.

    Returns the number placed: fewer than `gen.count` when the region jammed (the caller redraws).
    """
    weights = np.array([gen.shapes.circle, gen.shapes.rectangle, gen.shapes.polygon])
    weights = weights / weights.sum()
    x0, y0, x1, y1 = gen.region
    wall_gap = gen.clearance if gen.wall_clearance is None else gen.wall_clearance
    for k in range(gen.count):
        for _ in range(_OBSTACLE_TRIES):
            shape = int(rng.choice(3, p=weights))
            r = float(rng.uniform(*gen.size))
            cx, cy = float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1))
            if bounding:
                b = np.asarray(bounding)
                if np.any(np.hypot(b[:, 0] - cx, b[:, 1] - cy) < b[:, 2] + r + gen.clearance):
                    continue
            if walls.shape[0] and points_to_segments_distance([[cx, cy]], walls)[0] < r + wall_gap:
                continue
            bounding.append([cx, cy, r])
            if shape == 0:
                circles.append([cx, cy, r])
            elif shape == 1:
                # rectangle with half-diagonal r: random aspect, random rotation; a is the angle of
                # the diagonal, so the side ratio is tan(a) (default: between tan(22.5 deg) and its inverse)
                if gen.aspect is None:
                    a = float(rng.uniform(0.25, 0.75)) * np.pi / 2
                else:
                    a = float(np.arctan(rng.uniform(*gen.aspect)))
                polys.append(
                    rectangle_vertices(
                        (cx, cy), (2 * r * np.cos(a), 2 * r * np.sin(a)), rng.uniform(0, np.pi)
                    )
                )
            else:
                polys.append(random_convex_polygon(rng, (cx, cy), r))
            break
        else:
            return k
    return gen.count


class EpisodeSampler:
    """Draws episodes (and single-robot respawns) of one scenario."""

    def __init__(self, scenario: Scenario, radius: float = ROBOT_RADIUS):
        self.sc = scenario
        self.radius = radius
        self.n = scenario.n_robots
        self.walls = _wall_segments(scenario)
        self.fixed_circles, self.fixed_polys = _fixed_obstacles(scenario)
        r = scenario.robots
        if r.placement == "groups":
            self.group_of = np.concatenate([np.full(g.count, gi) for gi, g in enumerate(r.groups)])
        self.min_sep = max(r.min_separation, 2 * radius + 0.05)

    # -- static layout -------------------------------------------------------------------------------
    def sample_layout(self, rng: np.random.Generator) -> StaticLayout:
        """Fixed obstacles plus every random-obstacle group (redrawn whole when a region jams)."""
        for _ in range(_LAYOUT_TRIES):
            circles = [list(c) for c in self.fixed_circles]
            polys = [p.copy() for p in self.fixed_polys]
            bounding = [list(c) for c in circles] + [
                [*p.mean(axis=0), float(np.max(np.hypot(*(p - p.mean(axis=0)).T)))] for p in polys
            ]
            for gi, gen in enumerate(self.sc.random_obstacles):  # noqa: B007 - gi is in the error below
                placed = _sample_obstacles(gen, rng, circles, polys, bounding, self.walls)
                if placed < gen.count:
                    break
            else:
                return StaticLayout(np.asarray(circles, dtype=np.float64).reshape(-1, 3), polys, self.walls)
        raise ScenarioError(
            f"scenario '{self.sc.name}': field 'random_obstacles[{gi}]': could not place {gen.count} obstacles "
            f"in region {list(gen.region)} with clearance {gen.clearance} m ({placed} fit in the best of "
            f"{_LAYOUT_TRIES} tries); enlarge the region or lower count, size or clearance"
        )

    # -- robots --------------------------------------------------------------------------------------
    def _candidate(self, i: int, rng, base_angle: float | None):
        """One (start_xy, goal_xy) proposal for robot i under the placement rule."""
        r = self.sc.robots
        if r.placement == "random":
            return _uniform(rng, r.start_region), _uniform(rng, r.goal_region)
        if r.placement == "groups":
            g = r.groups[self.group_of[i]]
            return _uniform(rng, g.start_region), _uniform(rng, g.goal_region)
        if r.placement == "circle":
            if base_angle is None:
                a = float(rng.uniform(0, 2 * np.pi))
            else:
                a = base_angle + float(rng.normal(0.0, r.angle_jitter)) if r.angle_jitter > 0 else base_angle
            rad = float(rng.uniform(*r.radius))
            u = np.array([np.cos(a), np.sin(a)])
            c = np.asarray(r.center, dtype=np.float64)
            return c + rad * u, c - rad * u
        return np.asarray(r.starts[i][:2], dtype=np.float64), np.asarray(r.goals[i], dtype=np.float64)

    def _heading(self, i: int, rng, start, goal) -> float:
        r = self.sc.robots
        if r.placement == "fixed":
            return float(r.starts[i][2])
        if r.heading == "random":
            return float(rng.uniform(-np.pi, np.pi))
        th = float(np.arctan2(goal[1] - start[1], goal[0] - start[0]))
        if r.heading_noise > 0:
            th += float(rng.normal(0.0, r.heading_noise))
        return float(np.arctan2(np.sin(th), np.cos(th)))

    def _valid(self, layout, start, goal, other_starts, other_goals) -> bool:
        r = self.sc.robots
        need = self.radius + r.obstacle_clearance
        if not (r.min_goal_distance <= np.hypot(*(goal - start)) <= r.max_goal_distance):
            return False
        if len(other_starts) and np.min(np.hypot(*(np.asarray(other_starts) - start).T)) < self.min_sep:
            return False
        if len(other_goals) and np.min(np.hypot(*(np.asarray(other_goals) - goal).T)) < self.min_sep:
            return False
        return bool(np.all(layout.clearance(np.stack([start, goal])) >= need))

    def _place(self, i, rng, layout, other_starts, other_goals, base_angle):
        tries = 1 if self.sc.robots.placement == "fixed" else _ROBOT_TRIES
        for _ in range(tries):
            s, g = self._candidate(i, rng, base_angle)
            if self._valid(layout, s, g, other_starts, other_goals):
                return s, g
        return None

    def sample(self, rng: np.random.Generator) -> Episode:
        """A full episode: a new static layout and every robot's start pose and goal."""
        r = self.sc.robots
        for _ in range(_LAYOUT_TRIES):
            layout = self.sample_layout(rng)
            offset = float(rng.uniform(0, 2 * np.pi))
            starts, goals = [], []
            for i in range(self.n):
                base = offset + 2 * np.pi * i / self.n if r.placement == "circle" else None
                placed = self._place(i, rng, layout, starts, goals, base)
                if placed is None:
                    failed = i
                    break
                starts.append(placed[0])
                goals.append(placed[1])
            else:
                poses = np.array(
                    [
                        [*s, self._heading(i, rng, s, g)]
                        for i, (s, g) in enumerate(zip(starts, goals, strict=True))
                    ]
                )
                return Episode(
                    layout, poses.reshape(-1, 3), np.asarray(goals, dtype=np.float64).reshape(-1, 2)
                )
        raise ScenarioError(
            f"scenario '{self.sc.name}': field 'robots': could not place robot {failed} of {self.n} clear of the "
            f"obstacles (clearance {r.obstacle_clearance} m) and of the other robots (separation "
            f"{self.min_sep:.2f} m) in {_LAYOUT_TRIES} layouts; relax the regions or the counts"
        )

    def respawn(self, rng, layout: StaticLayout, i: int, poses: np.ndarray, goals: np.ndarray):
        """New (pose `(3,)`, goal `(2,)`) for robot i, clear of the others' current positions and goals.

        Returns None when no valid placement is found (the caller leaves the robot where it is).
        """
        others = np.arange(self.n) != i
        placed = self._place(i, rng, layout, poses[others, :2], goals[others], None)
        if placed is None:
            return None
        s, g = placed
        return np.array([*s, self._heading(i, rng, s, g)]), g


def _uniform(rng, rect) -> np.ndarray:
    x0, y0, x1, y1 = rect
    return np.array([rng.uniform(x0, x1), rng.uniform(y0, y1)])

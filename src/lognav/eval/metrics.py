"""Evaluation metrics (paper section IV-B, DESIGN section 8): per-episode records and their aggregate.

An `EpisodeRecord` holds, per robot, what one episode ended with; `EpisodeRecorder` fills it from a
`World` step by step; `aggregate(records)` turns any list of records (one scenario, or several pooled,
e.g. "Env. a" = env_a_crowd + env_a_narrow) into the reported figures, each with the count behind it:

  Ar                 robots that arrived (without collision) / robot-episodes          n: n_robot_episodes
  Aav                mean |w| (rad/s) over robot-steps where the robot was still going  n: n_robot_steps
                     (the applied w, `world.velocities` after a step, for robots active at its start)
  Aav_arrived        the same over the robot-steps of the robots that arrived only            n: n_arrived
                     (a robot that stands until the time limit adds steps of w ~ 0 to Aav; not to this)
  Atd                mean path length (m) of the robots that arrived                   n: n_arrived
  collision_*        robots that collided with static / robot / pedestrian / any, / robot-episodes
  timeout            robots still going at the time limit / robot-episodes
  time_to_goal       mean finish_step * dt (s) of the robots that arrived              n: n_arrived
  min_separation_*   per episode the smallest centre distance - 2 radius between any two robots over the
                     episode (m; negative = overlap at contact); mean and min over episodes   n: n_episodes
  min_clearance_*    per episode the smallest robot-to-static-obstacle gap (centre distance - radius);
                     mean and min over episodes                                               n: n_episodes
A mean over nothing is NaN (None in JSON) with its count 0. `Ar_se` is the standard error of Ar with the
episode as the sampling unit (`ar_standard_error`): the robots of one episode share their world and meet
each other, so they are not independent draws: over session 13's Table II rows this error is 0.95-3.07x the
binomial sqrt(Ar (1 - Ar) / n_robot_episodes) (median 1.44, most in the circles). Ar +- 1.96 Ar_se is a
95 % interval for the evaluation's noise over episodes; it says nothing of the spread between training seeds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from lognav.sim.constants import HIT_PEDESTRIAN, HIT_ROBOT, HIT_STATIC
from lognav.sim.geometry import points_to_circles_gap, points_to_segments_distance

METRIC_KEYS = (
    "Ar",
    "Ar_se",
    "Aav",
    "Aav_arrived",
    "Atd",
    "collision",
    "collision_static",
    "collision_robot",
    "collision_pedestrian",
    "timeout",
    "time_to_goal",
    "min_separation_mean",
    "min_separation_min",
    "min_clearance_mean",
    "min_clearance_min",
    "n_episodes",
    "n_robot_episodes",
    "n_robot_steps",
    "n_arrived",
)
"""Every key of `aggregate`'s result (and of each scenario's object in `lognav eval --json`)."""


@dataclass
class EpisodeRecord:
    """One episode's outcome per robot (arrays `(N,)`) and its episode-wide minima."""

    scenario: str
    seed: int
    dt: float
    arrived: np.ndarray
    collided: np.ndarray
    collision_kind: np.ndarray
    timed_out: np.ndarray
    path_length: np.ndarray
    finish_step: np.ndarray
    abs_w_sum: np.ndarray
    alive_steps: np.ndarray
    min_separation: float = math.nan
    min_clearance: float = math.nan
    steps: int = 0
    extra: dict = field(default_factory=dict)

    def __post_init__(self):
        self.arrived = np.asarray(self.arrived, dtype=bool)
        self.collided = np.asarray(self.collided, dtype=bool)
        self.collision_kind = np.asarray(self.collision_kind, dtype=np.int8)
        self.timed_out = np.asarray(self.timed_out, dtype=bool)
        self.path_length = np.asarray(self.path_length, dtype=np.float64)
        self.finish_step = np.asarray(self.finish_step, dtype=np.int64)
        self.abs_w_sum = np.asarray(self.abs_w_sum, dtype=np.float64)
        self.alive_steps = np.asarray(self.alive_steps, dtype=np.int64)

    @property
    def n(self) -> int:
        return int(self.arrived.shape[0])


def nearest_gaps(positions, radius: float) -> np.ndarray:
    """`(N,)` m: each of `(N, 2)` positions' centre distance to the nearest other one minus 2 radius (inf if
    N < 2)."""
    p = np.asarray(positions, dtype=np.float64).reshape(-1, 2)
    d = p[:, None, :] - p[None, :, :]
    dist = np.sqrt((d**2).sum(-1))
    np.fill_diagonal(dist, np.inf)
    return dist.min(1) - 2 * radius if p.shape[0] else np.zeros(0)


def min_pairwise_gap(positions, radius: float) -> float:
    """Smallest centre-to-centre distance minus 2 radius over all pairs of `(N, 2)` positions (NaN if N < 2)."""
    gaps = nearest_gaps(positions, radius)
    return float(gaps.min()) if gaps.size >= 2 else math.nan


class EpisodeRecorder:
    """Accumulates an `EpisodeRecord` from a `World`: `start(world)`, `step(world, was_active)` after every
    `world.step`, `finish(world, seed)`. Optionally keeps the trails `(T + 1, N, 2)`."""

    def __init__(self, keep_trails: bool = False, clearance: bool = True):
        self.keep_trails = keep_trails
        self.clearance = clearance

    def start(self, world) -> None:
        n = world.n
        self.abs_w_sum = np.zeros(n)
        self.alive_steps = np.zeros(n, dtype=np.int64)
        self.min_sep = math.inf
        self.min_clear = math.inf
        self.has_static = bool(len(world.circles) or len(world.segments))
        self.trails = [world.poses[:, :2].copy()] if self.keep_trails else None
        self._observe(world, np.ones(n, dtype=bool))

    def _observe(self, world, moved: np.ndarray) -> None:
        if world.n >= 2:
            self.min_sep = min(self.min_sep, min_pairwise_gap(world.poses[:, :2], world.radius))
        if self.clearance and self.has_static and moved.any():
            # robots that moved this step only (finished ones stand still); a disc cannot be inside a polygon
            # (it stops at contact), so the distance to the polygon edges is the clearance
            pts = world.poses[moved, :2]
            gap = np.minimum(
                points_to_circles_gap(pts, world.circles), points_to_segments_distance(pts, world.segments)
            )
            self.min_clear = min(self.min_clear, float(gap.min()) - world.radius)

    def step(self, world, was_active: np.ndarray) -> None:
        """Call after `world.step(...)`; `was_active` = `world.active` copied before that step."""
        self.abs_w_sum += np.abs(world.velocities[:, 1]) * was_active
        self.alive_steps += was_active
        self._observe(world, was_active)
        if self.keep_trails:
            self.trails.append(world.poses[:, :2].copy())

    def finish(self, world, seed: int) -> EpisodeRecord:
        return EpisodeRecord(
            scenario=world.name,
            seed=int(seed),
            dt=float(world.dt),
            arrived=world.arrived.copy(),
            collided=world.collided.copy(),
            collision_kind=world.collision_kind.copy(),
            timed_out=world.timed_out.copy(),
            path_length=world.path_length.copy(),
            finish_step=world.finish_step.copy(),
            abs_w_sum=self.abs_w_sum.copy(),
            alive_steps=self.alive_steps.copy(),
            min_separation=self.min_sep if math.isfinite(self.min_sep) else math.nan,
            min_clearance=self.min_clear if math.isfinite(self.min_clear) else math.nan,
            steps=int(world.step_count),
        )


def _mean(values) -> float:
    v = np.asarray(values, dtype=np.float64)
    return float(v.mean()) if v.size else math.nan


def ar_standard_error(ok_per_episode, robots_per_episode) -> float:
    """Standard error of the pooled rate sum(ok) / sum(n) with episodes as independent clusters.

    `(E,)` arrivals and `(E,)` robot counts per episode. The ratio estimator's linearised (sandwich)
    variance: E / (E - 1) * sum((ok_e - Ar n_e)^2) / (sum n_e)^2. With one robot per episode it is the
    binomial error with E - 1 in place of E; it is 0 when every episode has the same rate; NaN for fewer
    than two episodes.
    """
    ok = np.asarray(ok_per_episode, dtype=np.float64)
    n = np.asarray(robots_per_episode, dtype=np.float64)
    e, total = ok.size, n.sum()
    if e < 2 or total <= 0:
        return math.nan
    resid = ok - (ok.sum() / total) * n
    return float(math.sqrt(e / (e - 1) * float((resid**2).sum())) / total)


def aggregate(records: list[EpisodeRecord]) -> dict:
    """The metrics of the module docstring over all robot-episodes of `records` (keys: `METRIC_KEYS`)."""
    if not records:
        raise ValueError("aggregate() needs at least one episode record")
    cat = lambda name: np.concatenate([getattr(r, name) for r in records])  # noqa: E731
    arrived, collided, kind = cat("arrived"), cat("collided"), cat("collision_kind")
    timed_out, path, finish = cat("timed_out"), cat("path_length"), cat("finish_step")
    dt = np.concatenate([np.full(r.n, r.dt) for r in records])
    w_sum, alive = cat("abs_w_sum"), cat("alive_steps")
    n = int(arrived.size)
    ok = arrived & ~collided
    n_ok = int(ok.sum())
    n_steps = int(alive.sum())
    ar = n_ok / n if n else math.nan
    seps = np.array([r.min_separation for r in records], dtype=np.float64)
    clears = np.array([r.min_clearance for r in records], dtype=np.float64)
    seps, clears = seps[np.isfinite(seps)], clears[np.isfinite(clears)]
    return {
        "Ar": ar,
        "Ar_se": ar_standard_error(
            [int((r.arrived & ~r.collided).sum()) for r in records], [r.n for r in records]
        ),
        "Aav": float(w_sum.sum() / n_steps) if n_steps else math.nan,
        "Aav_arrived": float(w_sum[ok].sum() / alive[ok].sum()) if alive[ok].sum() else math.nan,
        "Atd": _mean(path[ok]),
        "collision": float(collided.mean()) if n else math.nan,
        "collision_static": float((collided & (kind == HIT_STATIC)).mean()) if n else math.nan,
        "collision_robot": float((collided & (kind == HIT_ROBOT)).mean()) if n else math.nan,
        "collision_pedestrian": float((collided & (kind == HIT_PEDESTRIAN)).mean()) if n else math.nan,
        "timeout": float(timed_out.mean()) if n else math.nan,
        "time_to_goal": _mean(finish[ok] * dt[ok]),
        "min_separation_mean": _mean(seps),
        "min_separation_min": float(seps.min()) if seps.size else math.nan,
        "min_clearance_mean": _mean(clears),
        "min_clearance_min": float(clears.min()) if clears.size else math.nan,
        "n_episodes": len(records),
        "n_robot_episodes": n,
        "n_robot_steps": n_steps,
        "n_arrived": n_ok,
    }


def jsonable(obj):
    """`obj` with NaN/inf floats as None and NumPy scalars as Python numbers (for `json.dumps`)."""
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [jsonable(v) for v in obj]
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj

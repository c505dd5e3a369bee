"""The multi-robot world: state arrays, `reset`, `step`, and the geometry the lidar sees.

State lives here and only here, as NumPy arrays:
  poses `(N, 3)` float64 (x, y, theta), goals `(N, 2)`, velocities `(N, 2)` last applied (v, w),
  active / arrived / collided / timed_out `(N,)` bool, collision_kind `(N,)` int8 (constants.HIT_*),
  path_length `(N,)` metres travelled, scans `(N, 960)` float32 metres, t seconds.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import NamedTuple

import numpy as np

from lognav.scenarios.schema import Scenario, load_scenario
from lognav.sim.constants import (
    DT,
    GOAL_TOLERANCE,
    MAX_RANGE,
    N_BEAMS,
    ROBOT_RADIUS,
    V_MAX,
    W_MAX,
)
from lognav.sim.generate import EpisodeSampler, StaticLayout
from lognav.sim.lidar import _ANGLE_FIRST, _ANGLE_STEP, BEAM_COS, BEAM_SIN, _cast_all
from lognav.sim.pedestrians import Pedestrians
from lognav.sim.physics import advance


def check_accel_limits(limits) -> tuple[float, float] | None:
    """`World(accel_limits=...)` as a `(m/s^2, rad/s^2)` float tuple (a list from YAML or a config is fine);
    None stays None. Raises ValueError unless two finite positive numbers."""
    if limits is None:
        return None
    values = tuple(float(a) for a in limits)
    if len(values) != 2 or not all(math.isfinite(a) and a > 0 for a in values):
        raise ValueError(f"accel_limits must be two positive numbers (m/s^2, rad/s^2), got {list(limits)}")
    return values


SUB_STEP_LENGTH = 0.02
"""Largest relative displacement (m) between two bodies within one collision sub-step."""

_ACTION_LOW = np.array([0.0, -W_MAX])
_ACTION_HIGH = np.array([V_MAX, W_MAX])


class Geometry(NamedTuple):
    """Exactly what the lidar sees now: static circles `(C, 3)`, segments `(S, 4)`, discs `(M, 3)`.

    discs holds the N robots first (row i = robot i), then the pedestrians that are present.
    """

    circles: np.ndarray
    segments: np.ndarray
    discs: np.ndarray


class StepResult(NamedTuple):
    """Views of the world's state after a step (overwritten by the next step: copy what you keep)."""

    poses: np.ndarray
    scans: np.ndarray
    arrived: np.ndarray
    collided: np.ndarray
    timed_out: np.ndarray
    done: bool


class World:
    """N differential-drive robots with 180-degree lidars among static and dynamic obstacles.

    `World.from_scenario("circle2", seed=0)` builds a world and its first episode. `reset(seed)` draws a
    new episode (the same seed gives the same episode, bit for bit; `seed=None` continues the stream).
    `step(actions)` with actions `(N, 2)` (v m/s, w rad/s) moves every robot for `dt` seconds.

    `robot_margin` (m, default 0) is a training option: two robots count as collided when their centres
    are closer than 2 * radius + robot_margin, so a policy trained with it learns to keep that much more
    room from the others. The lidar, the discs and every evaluation world keep the true radius.
    """

    robot_margin: float = 0.0  # class default: worlds pickled before the option existed unpickle with 0

    def __init__(
        self,
        scenario: Scenario,
        seed: int | None = 0,
        *,
        dt: float = DT,
        accel_limits: tuple[float, float] | None = None,
        respawn: bool | None = None,
        robot_margin: float = 0.0,
    ):
        if not (math.isfinite(robot_margin) and 0.0 <= robot_margin <= 2 * ROBOT_RADIUS):
            raise ValueError(f"robot_margin must be in [0, {2 * ROBOT_RADIUS}] m, got {robot_margin}")
        self.scenario = scenario
        self.name = scenario.name
        self.dt = dt
        self.radius = ROBOT_RADIUS
        self.goal_tolerance = GOAL_TOLERANCE
        self.max_range = MAX_RANGE
        self.accel_limits = check_accel_limits(accel_limits)
        self.respawn_enabled = scenario.respawn if respawn is None else respawn
        self.robot_margin = float(robot_margin)
        self.n = scenario.n_robots
        self.max_steps = int(round(scenario.time_limit / dt))
        self._sampler = EpisodeSampler(scenario, self.radius)
        self.pedestrians = Pedestrians(scenario.pedestrians)
        self.rng = np.random.default_rng(seed)
        self.scans = np.full((self.n, N_BEAMS), MAX_RANGE, dtype=np.float32)
        self._skip = np.arange(self.n, dtype=np.int64)
        self._robot_discs = np.full((self.n, 3), self.radius)
        self._robot_sub_steps = max(1, math.ceil(V_MAX * dt / SUB_STEP_LENGTH - 1e-9))
        self.reset(seed)

    @classmethod
    def from_scenario(cls, name_or_path: str | Path, seed: int | None = 0, **kwargs) -> World:
        """Build from a shipped scenario name or a YAML file path (see `lognav scenarios`)."""
        return cls(load_scenario(name_or_path), seed, **kwargs)

    # -- episode -------------------------------------------------------------------------------------
    def reset(self, seed: int | None = None) -> StepResult:
        """Draw a new episode; returns the state at t = 0 with scans cast."""
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self.episode_seed: int | None = None if seed is None else int(seed)
        ep = self._sampler.sample(self.rng)
        self.layout: StaticLayout = ep.layout
        self.poses = ep.starts.copy()
        self.starts = ep.starts.copy()
        self.goals = ep.goals.copy()
        n = self.n
        self.velocities = np.zeros((n, 2))
        self.active = np.ones(n, dtype=bool)
        self.arrived = np.zeros(n, dtype=bool)
        self.collided = np.zeros(n, dtype=bool)
        self.timed_out = np.zeros(n, dtype=bool)
        self.collision_kind = np.zeros(n, dtype=np.int8)
        self.path_length = np.zeros(n)
        self.finish_step = np.full(n, -1, dtype=np.int64)
        self.step_count = 0
        self.pedestrians.reset()
        self._cast()
        return self._result()

    @property
    def t(self) -> float:
        """Time since the episode started (s)."""
        return self.step_count * self.dt

    @property
    def done(self) -> bool:
        """True when no robot is still going (all arrived, collided or timed out)."""
        return not self.active.any()

    @property
    def circles(self) -> np.ndarray:
        return self.layout.circles

    @property
    def segments(self) -> np.ndarray:
        return self.layout.segments

    @property
    def polygons(self) -> list[np.ndarray]:
        return self.layout.polygons

    @property
    def walls(self) -> np.ndarray:
        return self.layout.walls

    def goal_distances(self) -> np.ndarray:
        """`(N,)` distance (m) from each robot's centre to its goal."""
        d = self.goals - self.poses[:, :2]
        return np.sqrt(d[:, 0] ** 2 + d[:, 1] ** 2)

    def geometry(self) -> Geometry:
        """Copies of what the lidar sees now (also what plots draw)."""
        return Geometry(self.layout.circles.copy(), self.layout.segments.copy(), self._discs().copy())

    # -- dynamics ------------------------------------------------------------------------------------
    def clip_actions(self, actions) -> np.ndarray:
        """`(N, 2)` float64 (v, w) clipped to [0, V_MAX] x [-W_MAX, W_MAX] (and acceleration limits)."""
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != (self.n, 2):
            raise ValueError(f"actions must have shape ({self.n}, 2) (v, w) for '{self.name}', got {a.shape}")
        if not math.isfinite(a.sum()):
            bad = np.flatnonzero(~np.isfinite(a).all(axis=1))
            raise ValueError(f"actions contain NaN or inf for robots {bad.tolist()}")
        out = np.clip(a, _ACTION_LOW, _ACTION_HIGH)
        if self.accel_limits is not None:
            dv = np.array(self.accel_limits) * self.dt
            np.clip(out, self.velocities - dv, self.velocities + dv, out=out)
        return out

    def step(self, actions) -> StepResult:
        """Advance `dt` seconds. Finished robots ignore their actions and stay where they are."""
        a = self.clip_actions(actions)
        a *= self.active[:, None]
        self.velocities = a
        peds = self.pedestrians
        peds_from, visible = peds.discs, peds.visible
        n_sub = self._robot_sub_steps
        if peds.p:
            peds.update(self.t + self.dt)
            visible = visible | peds.visible
            n_sub = max(1, math.ceil((V_MAX * self.dt + peds.max_step_length(self.dt)) / SUB_STEP_LENGTH))
        was_active = self.active.copy()
        advance(
            self.poses,
            a,
            self.active,
            self.goals,
            self.radius,
            self.goal_tolerance,
            self.dt,
            n_sub,
            2.0 * self.radius + self.robot_margin,
            self.layout.circles,
            self.layout.segments,
            peds_from,
            peds.discs,
            visible,
            self.arrived,
            self.collided,
            self.collision_kind,
            self.path_length,
        )
        self.step_count += 1
        if self.step_count >= self.max_steps:
            self.timed_out |= self.active
            self.active[:] = False
        self.finish_step[was_active & ~self.active] = self.step_count
        self._cast()
        return self._result()

    def respawn(self, indices) -> np.ndarray:
        """Give finished robots `indices` a new start and goal (training option). Returns those respawned.

        A robot for which no free placement is found this time stays finished.
        """
        done = []
        for i in np.atleast_1d(np.asarray(indices, dtype=np.int64)):
            new = self._sampler.respawn(self.rng, self.layout, int(i), self.poses, self.goals)
            if new is None:
                continue
            self.poses[i], self.goals[i] = new
            self.starts[i] = new[0]
            self.active[i] = True
            self.arrived[i] = self.collided[i] = self.timed_out[i] = False
            self.collision_kind[i] = 0
            self.path_length[i] = 0.0
            self.velocities[i] = 0.0
            self.finish_step[i] = -1
            done.append(int(i))
        if done:
            self._cast()
        return np.asarray(done, dtype=np.int64)

    # -- sensing -------------------------------------------------------------------------------------
    def _discs(self) -> np.ndarray:
        """`(N + P', 3)` robot discs (row i = robot i) then the P' pedestrians present now."""
        buf = self._robot_discs
        buf[:, :2] = self.poses[:, :2]
        if not self.pedestrians.p:
            return buf
        peds = self.pedestrians.discs[self.pedestrians.visible]
        return np.concatenate([buf, peds]) if peds.shape[0] else buf

    def _cast(self) -> None:
        lay = self.layout
        _cast_all(
            self.poses,
            lay.circles,
            lay.segments,
            lay.walls.shape[0],
            self._discs(),
            self._skip,
            BEAM_COS,
            BEAM_SIN,
            _ANGLE_FIRST,
            _ANGLE_STEP,
            self.max_range,
            self.scans,
        )
        lid = self.scenario.lidar
        if lid.noise_std > 0:  # on returns only: a miss stays a miss
            hit = self.scans < self.max_range
            noise = self.rng.normal(0.0, lid.noise_std, self.scans.shape).astype(np.float32)
            self.scans[hit] = np.clip(self.scans[hit] + noise[hit], 0.0, np.nextafter(self.max_range, 0))
        if lid.dropout > 0:
            self.scans[self.rng.random(self.scans.shape) < lid.dropout] = self.max_range

    def _result(self) -> StepResult:
        return StepResult(self.poses, self.scans, self.arrived, self.collided, self.timed_out, self.done)

"""ORCA (optimal reciprocal collision avoidance) through `pyrvo` (RVO2 bindings), driven by a unicycle adapter.

ORCA is the classical reference of the evaluation, and it is *privileged*: it reads every other robot's
true position and velocity from the world (no lidar, no communication model), and the static obstacles as
exact polygons. Learned policies see only their own 180-degree lidar. Say so next to any ORCA number.

What ORCA is given (rebuilt per episode, and again whenever a robot finishes):
  * static obstacles: circles as circumscribing 12-gons, convex polygons as they are (counter-clockwise),
    walls as 2 cm thick rectangles around the segment; then `process_obstacles()`;
  * one ORCA agent per robot still going, with its true position and its true current velocity
    v (cos theta, sin theta); radius `ROBOT_RADIUS + safety_margin`, max speed `V_MAX`;
  * finished robots (arrived or collided stay where they are, as obstacles for the others) become static
    12-gon obstacles of the agent radius: ORCA then takes full responsibility for avoiding them (a static
    ORCA *agent* would be assumed to do half of the avoiding, which it never does);
  * pedestrians, where a scenario has them, as agents with their true velocity (finite difference of their
    positions) as both velocity and preferred velocity.
Preferred velocity: towards the goal at `V_MAX`, scaled by `min(1, distance / slow_radius)` near the goal,
plus a random vector of at most `perturbation` (0.1 m/s) in any direction, drawn from the controller's
own generator re-seeded at every episode start (reproducible, and the world's random stream is not
touched). It breaks perfect symmetries, as RVO2's examples do: without it four robots swapping across
a cross stop for good, 0.32 m from the centre.

Differential-drive adapter (`unicycle_from_velocity`): with e the heading error between the robot's
heading and the direction of the ORCA velocity u,
    w = clip(k_w * e, -W_MAX, W_MAX),   v = clip(|u| * max(cos e, 0), 0, V_MAX);
the robot turns towards u and drives at its speed scaled by how well it faces it (it turns on the spot
when u points behind it). Below `min_speed` the velocity is treated as "stop" (v = w = 0). These are the
same action limits as every learned policy; the world clips again anyway.
A unicycle cannot follow u exactly: driving along its heading while it turns, it drifts into the ORCA
margin and scrapes walls (measured: 3-15 % of robots hit static obstacles, on every scenario with walls or
obstacles). So, with `heading_feasible` (default), v is further capped to the largest speed along the
heading that satisfies the agent's ORCA *obstacle* half-planes of this step (`heading_speed_limits`):
no static collisions remain. Capping by the agent-agent half-planes too freezes crowds, so they are not.

Defaults (documented choices, not from the paper; tuned on seeds 0-9 and 100-119, not on the report
seeds' results alone): safety margin 0.05 m, neighbour distance 4 m, 10 neighbours, time horizon 4.0 s for
agents and 1.0 s for obstacles, k_w = 3.0, slow radius 0.5 m.

Known limits, measured: the preferred velocity points straight at the goal (no global planner), so ORCA
stalls behind walls and in the corridors (env_a_narrow, corridor: about half the robots time out), and
dense crowds around central obstacles (circle2) freeze into the classic ORCA deadlock (|u| -> 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lognav.sim.constants import ROBOT_RADIUS, V_MAX, W_MAX

_FAR = 1.0e4  # where hidden pedestrians are parked


@dataclass(frozen=True)
class OrcaParams:
    """ORCA and adapter parameters (see the module docstring)."""

    safety_margin: float = 0.05
    neighbor_dist: float = 4.0
    max_neighbors: int = 10
    time_horizon: float = 4.0
    time_horizon_obst: float = 1.0
    circle_sides: int = 12
    wall_thickness: float = 0.02
    k_w: float = 3.0
    slow_radius: float = 0.5
    min_speed: float = 1e-3
    heading_feasible: bool = True
    perturbation: float = 0.1
    perturbation_seed: int = 0


def wrap_angle(a):
    """Angles wrapped to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def unicycle_from_velocity(
    headings,
    velocities,
    k_w: float = 3.0,
    min_speed: float = 1e-3,
    v_max: float = V_MAX,
    w_max: float = W_MAX,
) -> np.ndarray:
    """Differential-drive adapter: `(N,)` headings (rad), `(N, 2)` desired world velocities -> `(N, 2)` (v, w).

    e = wrap(atan2(u_y, u_x) - heading); w = clip(k_w e, +-w_max); v = clip(|u| max(cos e, 0), 0, v_max).
    A desired speed below `min_speed` gives (0, 0).
    """
    th = np.asarray(headings, dtype=np.float64).reshape(-1)
    u = np.asarray(velocities, dtype=np.float64).reshape(-1, 2)
    speed = np.hypot(u[:, 0], u[:, 1])
    e = wrap_angle(np.arctan2(u[:, 1], u[:, 0]) - th)
    w = np.clip(k_w * e, -w_max, w_max)
    v = np.clip(speed * np.maximum(np.cos(e), 0.0), 0.0, v_max)
    still = speed < min_speed
    v[still] = 0.0
    w[still] = 0.0
    return np.stack([v, w], axis=1)


def circle_polygon(x: float, y: float, r: float, sides: int = 12) -> np.ndarray:
    """`(sides, 2)` counter-clockwise regular polygon circumscribing the circle (x, y, r)."""
    R = r / math.cos(math.pi / sides)
    a = np.arange(sides) * (2 * math.pi / sides)
    return np.stack([x + R * np.cos(a), y + R * np.sin(a)], axis=1)


def segment_rectangle(x1: float, y1: float, x2: float, y2: float, thickness: float = 0.02) -> np.ndarray:
    """`(4, 2)` counter-clockwise rectangle of width `thickness` around the segment (x1, y1)-(x2, y2)."""
    d = np.array([x2 - x1, y2 - y1], dtype=np.float64)
    length = float(np.hypot(*d))
    if length < 1e-12:
        return circle_polygon(x1, y1, thickness / 2, 8)
    d /= length
    n = np.array([-d[1], d[0]]) * (thickness / 2)
    t = d * (thickness / 2)
    a = np.array([x1, y1]) - t
    b = np.array([x2, y2]) + t
    return np.array([a - n, b - n, b + n, a + n])


def static_obstacle_polygons(world, params: OrcaParams = OrcaParams()) -> list[np.ndarray]:
    """The world's static geometry as counter-clockwise polygons for ORCA."""
    polys = [circle_polygon(x, y, r, params.circle_sides) for x, y, r in world.circles]
    polys += [np.asarray(p, dtype=np.float64) for p in world.polygons]
    polys += [segment_rectangle(*w, thickness=params.wall_thickness) for w in world.walls]
    return polys


class OrcaController:
    """ORCA for every robot of a world (privileged: true positions and velocities of all robots).

    `reset(world)` at an episode start, then `act(world) -> (N, 2)` (v, w) before every step.
    """

    name = "orca"
    privileged = True

    def __init__(self, params: OrcaParams | None = None):
        import pyrvo  # the RVO2 bindings: a dependency of lognav

        self._pyrvo = pyrvo
        self.params = params or OrcaParams()
        self._sim = None
        self._finished_key: bytes | None = None
        self._agent_robots = np.zeros(0, dtype=np.int64)
        self._ped_prev: np.ndarray | None = None

    # -- simulator -------------------------------------------------------------------------------------
    def _build(self, world, going: np.ndarray) -> None:
        p = self.params
        radius = ROBOT_RADIUS + p.safety_margin
        sim = self._pyrvo.RVOSimulator(
            float(world.dt),
            p.neighbor_dist,
            p.max_neighbors,
            p.time_horizon,
            p.time_horizon_obst,
            radius,
            V_MAX,
        )
        for poly in self._static:
            sim.add_obstacle([tuple(map(float, v)) for v in poly])
        for i in np.flatnonzero(~going):  # finished robots: static obstacles of the agent radius
            x, y = world.poses[i, :2]
            sim.add_obstacle([tuple(map(float, v)) for v in circle_polygon(x, y, radius, p.circle_sides)])
        sim.process_obstacles()
        self._agent_robots = np.flatnonzero(going)
        for _ in self._agent_robots:
            sim.add_agent((0.0, 0.0))
        for k in range(world.pedestrians.p):
            r = float(world.pedestrians.discs[k, 2])
            sim.add_agent(
                (_FAR, _FAR), p.neighbor_dist, p.max_neighbors, p.time_horizon, p.time_horizon_obst, r, 2.0
            )
        self._sim = sim
        self._finished_key = (~going).tobytes()

    def reset(self, world) -> None:
        self._static = static_obstacle_polygons(world, self.params)
        self._rng = np.random.default_rng(self.params.perturbation_seed)
        self._ped_prev = world.pedestrians.discs[:, :2].copy() if world.pedestrians.p else None
        self._build(world, world.active.copy())

    def preferred_velocities(self, world) -> np.ndarray:
        """`(N, 2)` towards each goal at V_MAX, slowed within `slow_radius` of it."""
        d = world.goals - world.poses[:, :2]
        dist = np.hypot(d[:, 0], d[:, 1])
        speed = V_MAX * np.minimum(1.0, dist / self.params.slow_radius)
        pref = d * (speed / np.maximum(dist, 1e-9))[:, None]
        eps = self.params.perturbation
        if eps > 0:  # break perfect symmetries (as RVO2's own examples do); seeded: runs stay reproducible
            ang = self._rng.uniform(0.0, 2 * np.pi, world.n)
            pref += (
                eps * self._rng.uniform(0.0, 1.0, world.n)[:, None] * np.stack([np.cos(ang), np.sin(ang)], 1)
            )
        return pref

    def desired_velocities(self, world) -> np.ndarray:
        """`(N, 2)` the ORCA velocity of each robot (0 for finished robots)."""
        going = world.active
        if self._sim is None or (~going).tobytes() != self._finished_key:
            self._build(world, going.copy())
        sim = self._sim
        pref = self.preferred_velocities(world)
        v, th = world.velocities[:, 0], world.poses[:, 2]
        vel = np.stack([v * np.cos(th), v * np.sin(th)], axis=1)
        for a, i in enumerate(self._agent_robots):
            sim.set_agent_position(a, (float(world.poses[i, 0]), float(world.poses[i, 1])))
            sim.set_agent_velocity(a, (float(vel[i, 0]), float(vel[i, 1])))
            sim.set_agent_pref_velocity(a, (float(pref[i, 0]), float(pref[i, 1])))
        peds = world.pedestrians
        if peds.p:
            now = peds.discs[:, :2]
            pv = (now - self._ped_prev) / world.dt if self._ped_prev is not None else np.zeros_like(now)
            self._ped_prev = now.copy()
            base = len(self._agent_robots)
            for k in range(peds.p):
                if peds.visible[k]:
                    pos, vk = (float(now[k, 0]), float(now[k, 1])), (float(pv[k, 0]), float(pv[k, 1]))
                else:
                    pos, vk = (_FAR + 10.0 * k, _FAR), (0.0, 0.0)
                sim.set_agent_position(base + k, pos)
                sim.set_agent_velocity(base + k, vk)
                sim.set_agent_pref_velocity(base + k, vk)
        sim.do_step()
        out = np.zeros((world.n, 2))
        for a, i in enumerate(self._agent_robots):
            out[i] = sim.get_agent_velocity(a).to_tuple()
        return out

    def heading_speed_limits(self, world) -> np.ndarray:
        """`(N,)` the largest speed along each robot's heading that satisfies its ORCA obstacle half-planes of
        the last `do_step` (inf when unconstrained, 0 when no forward speed does: stop and turn).

        RVO2 puts the obstacle lines first and then exactly one line per agent neighbour, so the obstacle
        lines are the first `num_orca_lines - num_agent_neighbors`. Agent lines are left out: capping by
        them too freezes dense crowds (everyone waits for the others to turn), measured on circle1/2.
        """
        sim = self._sim
        lim = np.full(world.n, np.inf)
        for a, i in enumerate(self._agent_robots):
            hx, hy = math.cos(world.poses[i, 2]), math.sin(world.poses[i, 2])
            lo, hi = 0.0, math.inf
            n_obst = sim.get_agent_num_orca_lines(a) - sim.get_agent_num_agent_neighbors(a)
            for k in range(n_obst):
                (dx, dy), (px, py) = sim.get_agent_orca_line(a, k)
                # feasible: det(d, s h - p) >= 0  <=>  s det(d, h) >= det(d, p)
                dh, dp = dx * hy - dy * hx, dx * py - dy * px
                if dh > 1e-9:
                    lo = max(lo, dp / dh)
                elif dh < -1e-9:
                    hi = min(hi, dp / dh)
                elif dp > 0:
                    hi = 0.0
            lim[i] = hi if hi >= lo else 0.0
        return np.maximum(lim, 0.0)

    def act(self, world) -> np.ndarray:
        u = self.desired_velocities(world)
        p = self.params
        act = unicycle_from_velocity(world.poses[:, 2], u, p.k_w, p.min_speed)
        if p.heading_feasible:
            np.minimum(act[:, 0], self.heading_speed_limits(world), out=act[:, 0])
        act[~world.active] = 0.0
        return act

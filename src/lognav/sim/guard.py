"""A safety guard between a policy's command and the motors: slow down where the scan says contact, and
where the goal would be inside the turning circle.

Not part of the paper's method (Table II runs without it). `guard_commands` keeps each robot's turn rate
``w`` and lowers its speed ``v`` to the largest of ``levels`` fractions of it (1, 3/4, 1/2, 1/4, then 0
for ``levels = 5``) whose arc, driven at constant (v, w) for ``horizon`` seconds, keeps the robot's disc
inflated by ``margin`` off every lidar return that the motion brings closer. A disc turning on the spot
sweeps nothing, so ``v = 0`` is always allowed and ``w`` is never changed. A return the robot moves away
from (a wall it already grazes beside or behind it) does not block, so a robot inside the margin can
still leave.

With the goal given, `reach_cap` first lowers v so that the goal is never inside the robot's tightest
turning circle at that speed (session 25: 44 of the 47 timeouts of the shipped logmap-comb1 behind the
collision guard in the cross were robots circling within 1 m of their goal).

The guard sees one scan, now: other robots and people move during the horizon, and only ``margin`` and
the horizon's look-ahead cover that. It is a last line of defence for a deployed policy, not a planner:
it turns collisions into stops, and a stopped robot can time out instead.

The arc is checked at ``steps`` instants ``t_k = k * horizon / steps`` (k = 1..steps): at 0.6 m/s and the
defaults that is every 0.03 m, a tenth of the robot's diameter; between two instants the disc can come
about 1 mm nearer than at either (tested along 400 instants).

It sits in `lognav.sim` (numpy only) because the evaluator (`lognav eval --guard`) and the torch-free
robot side (`lognav ros-node`, ``~guard``, on by default) both call it.
"""

from __future__ import annotations

import numpy as np

from lognav.sim.constants import BEAM_ANGLES, DT, MAX_RANGE, N_BEAMS, ROBOT_RADIUS, W_MAX

MARGIN = 0.02
"""Default clearance (m) kept between the robot's disc and a return it approaches."""

HORIZON = 0.4
"""Default look-ahead (s): four control steps of 0.1 s."""

FAR = 1.0e6
"""Range (m) standing for "no point" in the guard's arrays: never within reach."""


def arc_points(v: np.ndarray, w: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Robot-frame positions (x ahead, y left, m) after driving (v, w) from the origin for times t.

    ``v``, ``w`` broadcast against ``t`` (any shapes); exact unicycle arcs, straight when ``w = 0``:
    x = v t sin(w t) / (w t), y = v t (1 - cos(w t)) / (w t).
    """
    a = np.asarray(w) * t
    s = np.asarray(v) * t
    x = s * np.sinc(a / np.pi)  # np.sinc(z) = sin(pi z) / (pi z)
    y = s * (a / 2.0) * np.sinc(a / (2.0 * np.pi)) ** 2  # (1 - cos a) / a = (a / 2) sinc(a / 2)^2
    return x, y


def reach_cap(commands, goals, w_max: float = W_MAX) -> np.ndarray:
    """`(N, 2)` commands (v m/s, w rad/s) and `(N, 2)` goals (x ahead, y left, m, robot frame) -> `(N, 2)`
    float64 commands with v capped at ``w_max * d^2 / (2 |y|)`` (d = goal distance), w unchanged.

    At speed v the tightest turn has radius ``v / w_max``; a goal inside either of the two circles of that
    radius tangent to the heading (``d^2 < 2 |y| v / w_max``) cannot be reached at that speed, and a
    policy that keeps it circles the goal until the time limit. After the cap the goal is never inside.
    """
    cmd = np.array(commands, dtype=np.float64, copy=True).reshape(-1, 2)
    g = np.asarray(goals, dtype=np.float64).reshape(-1, 2)
    if g.shape != cmd.shape:
        raise ValueError(f"reach_cap: goals {g.shape} must be (N, 2) for commands {cmd.shape}")
    side = np.abs(g[:, 1])
    ahead2 = np.divide(g[:, 0] ** 2, side, out=np.full_like(side, np.inf), where=side > 0.0)
    cap = 0.5 * w_max * (side + ahead2)  # w_max d^2 / (2 |y|), inf straight ahead or behind (y = 0)
    cmd[:, 0] = np.minimum(cmd[:, 0], cap)
    return cmd


def guard_commands(
    scans,
    commands,
    goals=None,
    velocity=None,
    accel=None,
    radius: float = ROBOT_RADIUS,
    margin: float = MARGIN,
    horizon: float = HORIZON,
    steps: int = 8,
    levels: int = 5,
    dt: float = DT,
) -> np.ndarray:
    """`(N, 960)` scans (m, at `BEAM_ANGLES`, `MAX_RANGE` = no return) and `(N, 2)` commands (v m/s, w
    rad/s) -> `(N, 2)` float64 commands with the same w and v lowered where the arc would touch a return.

    With ``goals`` (`(N, 2)` m, robot frame) v is first capped by `reach_cap`, so that the goal stays
    reachable, and then checked against the scan.

    With ``accel`` ((m/s^2, rad/s^2): the base's limits on the change of v and w) and ``velocity`` (`(N, 2)`
    the (v, w) it runs at now), each candidate is checked as the base will execute it: the next step's
    (v, w) is the candidate moved at most ``accel * dt`` from ``velocity``, and the arc runs for one step
    plus the time to brake from that v to a stop (at least ``horizon``), at that constant (v, w). That
    overstates the distance a braking robot covers (``v dt + v^2 / (2 a)`` against ``v (dt + v / a)``);
    its path curls tighter than the arc. If no candidate is free, v = 0 asks for the hardest braking.
    """
    scans = np.asarray(scans, dtype=np.float64)
    cmd = np.array(commands, dtype=np.float64, copy=True).reshape(-1, 2)
    if goals is not None:
        cmd = reach_cap(cmd, goals)
    if scans.ndim != 2 or scans.shape != (cmd.shape[0], N_BEAMS):
        raise ValueError(f"guard: scans {scans.shape} must be (N, {N_BEAMS}) for commands {cmd.shape}")
    if levels < 2 or steps < 1 or horizon <= 0.0 or margin < 0.0:
        raise ValueError(
            f"guard: need levels >= 2, steps >= 1, horizon > 0, margin >= 0 (got "
            f"{levels}, {steps}, {horizon}, {margin})"
        )
    v = np.maximum(cmd[:, 0], 0.0)
    fractions = np.linspace(1.0, 0.0, levels)[:-1]  # (L,) the last level, 0, is always free
    v_try = v[:, None] * fractions[None, :]  # (N, L)
    w_try = np.broadcast_to(cmd[:, 1:2], v_try.shape)
    if accel is None:
        t = horizon * np.arange(1, steps + 1) / steps  # (K,)
        reach = float(v.max(initial=0.0)) * horizon
    else:
        a_v, a_w = (float(x) for x in accel)
        now = np.asarray(velocity, dtype=np.float64).reshape(-1, 2) if velocity is not None else None
        if now is None or now.shape != cmd.shape or a_v <= 0.0 or a_w <= 0.0:
            raise ValueError(
                f"guard: accel {accel} needs positive limits and velocity (N, 2) for {cmd.shape}"
            )
        v_try = np.clip(v_try, (now[:, 0] - a_v * dt)[:, None], (now[:, 0] + a_v * dt)[:, None])
        w_try = np.clip(w_try, (now[:, 1] - a_w * dt)[:, None], (now[:, 1] + a_w * dt)[:, None])
        h = np.maximum(horizon, dt + v_try / a_v)  # (N, L): one step, then braking to a stop
        k = int(np.ceil(steps * h.max() / horizon))
        t = h[..., None] * np.arange(1, k + 1) / k  # (N, L, K)
        reach = float((v_try * h).max(initial=0.0))
    clear = radius + margin
    reach += clear  # no return farther than this can be touched
    near = (scans < MAX_RANGE) & (scans < reach)
    cols = np.flatnonzero(near.any(axis=0))
    if cols.size == 0:
        return cmd
    r = np.where(near[:, cols], scans[:, cols], FAR)  # (N, P); FAR: not a point for this robot
    px = r * np.cos(BEAM_ANGLES[cols])
    py = r * np.sin(BEAM_ANGLES[cols])
    x, y = arc_points(v_try[..., None], w_try[..., None], t)  # (N, L, K)
    d2 = (x[..., None] - px[:, None, None, :]) ** 2 + (y[..., None] - py[:, None, None, :]) ** 2
    closer = (d2 < clear * clear) & (d2 < (r * r)[:, None, None, :])  # (N, L, K, P)
    free = ~closer.any(axis=(2, 3))  # (N, L)
    first = np.where(free.any(axis=1), free.argmax(axis=1), levels - 1)
    scale = np.append(fractions, 0.0)[first]
    cmd[:, 0] = v * scale
    return cmd


def guard_command(scan, v: float, w: float, goal, velocity=None, **options) -> float:
    """One robot: a `(960,)` scan, its command and its goal (x, y robot frame) -> the guarded v (float).

    `guard_commands` on a batch of one, for the robot side (`ScanController`, `lognav ros-node`);
    ``velocity`` is the measured (v, w) for the braking check, ``options`` the rest of its keywords.
    """
    if velocity is not None:
        options["velocity"] = [velocity]
    return float(guard_commands(np.asarray(scan)[None, :], [(v, w)], goals=[goal], **options)[0, 0])

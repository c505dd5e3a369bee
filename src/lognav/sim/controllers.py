"""Scripted controllers: a go-to-goal heading controller for demos, tests and as a reference policy."""

from __future__ import annotations

import numpy as np

from lognav.sim.constants import V_MAX, W_MAX


def goal_seek(poses, goals, k_w: float = 2.0, slow_angle: float = np.pi / 3) -> np.ndarray:
    """Turn towards the goal and drive: `(N, 3)` poses, `(N, 2)` goals -> `(N, 2)` (v, w) within limits.

    w = k_w * heading error (clipped to W_MAX); v = V_MAX * max(0, cos(err)) scaled down linearly when the
    heading error exceeds `slow_angle`, so the robot turns on the spot when facing away. It ignores
    obstacles: it is the baseline every learned policy must beat, not an avoidance method.
    """
    p = np.asarray(poses, dtype=np.float64)
    d = np.asarray(goals, dtype=np.float64) - p[:, :2]
    err = np.arctan2(d[:, 1], d[:, 0]) - p[:, 2]
    err = (err + np.pi) % (2 * np.pi) - np.pi
    w = np.clip(k_w * err, -W_MAX, W_MAX)
    v = (
        V_MAX
        * np.clip(np.cos(err), 0.0, 1.0)
        * np.clip(1.0 - (np.abs(err) - slow_angle) / slow_angle, 0.0, 1.0)
    )
    return np.stack([v, w], axis=1)
